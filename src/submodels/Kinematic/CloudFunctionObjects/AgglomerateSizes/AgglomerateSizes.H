/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::AgglomerateSizes

Group
    grpLagrangianIntermediateFunctionObjects

Description
    The size distribution of the agglomerates of collisionModel
    cohesiveHardSphere (agglomerateModel equalVolume, the paper's): at every
    write, the number of agglomerates and the share of the primaries in
    clusters of each size, over all processors.

    An agglomerate of N primaries of diameter d0 is a sphere of their
    volume, of diameter N^(1/3) d0: the size of a parcel is the number of
    primary volumes in it, (d/d0)^3, which must be a whole number to 1e-6
    (primaries of one diameter), or the run stops naming the parcel. The
    share of size N is N times its parcels over all the primaries in
    flight (deposits are not in the cloud).

    Written to postProcessing/<cloud>/agglomerates/:
    - <time>/sizes.dat at every write: the full histogram, one row a size
      (size, parcels, primaries, share);
    - <startTime>/shares.dat, a row a write: time, parcels, agglomerates
      (parcels of two primaries or more), primaries, and the shares of
      sizes 1, 2, 3 and 4 or more;
    and a line in the log.

Usage
    In constant/kinematicCloudProperties, with libs ("libcohesiveHardSphere.so")
    in system/controlDict:
    \verbatim
    cloudFunctions
    {
        agglomerates
        {
            type            agglomerateSizes;
            primaryDiameter 1e-5;       // [m], the primaries' diameter
        }
    }
    \endverbatim

SourceFiles
    AgglomerateSizes.C

See also
    Foam::CohesiveHardSphere
    Foam::AgglomerateInjector
    doc/function-objects.md

\*---------------------------------------------------------------------------*/

#ifndef AgglomerateSizes_H
#define AgglomerateSizes_H

#include "CloudFunctionObject.H"
#include "Map.H"
#include "writeFile.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class AgglomerateSizes Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class AgglomerateSizes
:
    public CloudFunctionObject<CloudType>
{
    // Private data

        //- Diameter of the primaries [m]
        scalar primaryDiameter_;

        //- postProcessing/<cloud>/agglomerates/<startTime>/shares.dat
        functionObjects::writeFile file_;


    // Private Member Functions

        //- Parcels by size, over all processors (on the master)
        Map<label> histogram() const;

        //- Write the histogram and the shares
        virtual void write();


public:

    //- Runtime type information
    TypeName("agglomerateSizes");


    // Constructors

        //- Construct from dictionary
        AgglomerateSizes
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        AgglomerateSizes(const AgglomerateSizes<CloudType>& as);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new AgglomerateSizes<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~AgglomerateSizes() = default;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "AgglomerateSizes.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
