/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::AgglomerateInjector

Description
    Puts the agglomerates of the cohesive hard-sphere model into a cloud
    (Kosinski & Hoffmann 2010, Section 7): each one as one new parcel of one
    particle, made at a parent's position and then moved to the pair's
    centre of mass by a ParcelMover (across cyclic and processor patches
    when the pair straddles one), with the agglomerate's diameter,
    velocity and spin, its density from its mass and volume, and the parcel
    type, age and key (origProc, origId) of the parent it is made at, the
    parent of the smallest key, which the parcel replaces: its key does not
    depend on the processor that makes it. Its spin is the agglomerate's (Eq. 23); as a
    sphere its angular momentum is then (2/5) M r_agg^2 omega_agg.

Usage
    \verbatim
    AgglomerateInjector<CloudType> injector(cloud, mover);
    injector.inject(o.agglomerate, parent, centre - parent.position());
    injector.remove(parent);                // each parent, once injected
    mover.move();                           // the agglomerates to their centres
    \endverbatim

SourceFiles
    AgglomerateInjector.C

See also
    Foam::cohesiveHardSphereLaw
    Foam::ParcelMover
    Foam::CohesiveHardSphere

\*---------------------------------------------------------------------------*/

#ifndef AgglomerateInjector_H
#define AgglomerateInjector_H

#include "cohesiveHardSphereLaw.H"
#include "ParcelMover.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class AgglomerateInjector Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class AgglomerateInjector
{
public:

    typedef typename CloudType::parcelType parcelType;


private:

    // Private data

        CloudType& cloud_;

        ParcelMover<CloudType>& mover_;


public:

    // Constructors

        AgglomerateInjector(CloudType& cloud, ParcelMover<CloudType>& mover);


    // Member Functions

        //- Add the agglomerate as a new parcel like parent, at the parent's
        //  position, to be moved by the mover to parent.position() + toCentre
        parcelType& inject
        (
            const cohesiveHardSphereLaw::sphere& agglomerate,
            const parcelType& parent,
            const vector& toCentre
        );

        //- Remove a parent from the cloud
        void remove(parcelType& parent);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "AgglomerateInjector.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
