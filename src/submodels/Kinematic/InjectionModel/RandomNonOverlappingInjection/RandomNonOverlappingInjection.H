/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::RandomNonOverlappingInjection

Group
    grpLagrangianIntermediateInjectionSubModels

Description
    Injects, at the start of injection, exactly nParticles parcels of one
    particle each at random, non-overlapping positions filling the whole
    mesh: uniform in the mesh's bounding box (in its mid-plane for 2-D
    meshes), kept when inside the mesh, at least a radius plus minGap from
    every wall face, and at least the sum of radii plus minGap from every
    particle placed before, periodic images across cyclic patches included
    (random sequential addition). The diameters and positions follow from
    the seed alone, so a run is reproducible, and the same decomposed: every
    processor draws the same candidates, decides each with the others, and
    injects those in its cells. Particles start at rest (velocity zero) or
    with the fluid velocity of their cell (velocity fluid).

    The placement stops with an error when a particle finds no place in
    1000 tries per particle: the packing is too dense for random addition.

Usage
    In constant/kinematicCloudProperties, subModels, with
    libs ("libcohesiveHardSphere.so") in system/controlDict:
    \verbatim
    injectionModels
    {
        particles
        {
            type            randomNonOverlappingInjection;
            SOI             0;
            massTotal       0;              // unused: the count is given
            parcelBasisType fixed;
            nParticle       1;
            nParticles      20000;
            seed            1;
            velocity        fluid;          // zero | fluid
            minGap          0;              // [m], >= 0
            sizeDistribution
            {
                type        fixedValue;
                fixedValueDistribution { value 10e-6; }
            }
        }
    }
    \endverbatim

SourceFiles
    RandomNonOverlappingInjection.C

See also
    Foam::ManualInjection
    Foam::CohesiveHardSphere
    doc/injection.md

\*---------------------------------------------------------------------------*/

#ifndef RandomNonOverlappingInjection_H
#define RandomNonOverlappingInjection_H

#include "InjectionModel.H"
#include "Random.H"
#include "Enum.H"
#include "distributionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                 Class RandomNonOverlappingInjection Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class RandomNonOverlappingInjection
:
    public InjectionModel<CloudType>
{
public:

    // Public data types

        //- The particles' velocity at injection
        enum class startVelocity { zero, fluid };

        //- Names of startVelocity
        static const Enum<startVelocity> startVelocityNames;


private:

    // Private data

        //- Number of particles
        label nParticles_;

        //- Seed of the diameters and positions
        label seed_;

        //- Their random numbers, the same on every processor (the cloud's
        //  own generator is seeded by processor)
        Random rnd_;

        //- At rest, or with the fluid's velocity
        startVelocity velocity_;

        //- Least surface gap between particles, and to walls [m]
        scalar minGap_;

        //- Diameters and positions, and where they are in the mesh
        scalarList diameters_;
        List<point> positions_;
        labelList cells_;
        labelList tetFaces_;
        labelList tetPts_;


    // Private Member Functions

        //- Place the particles
        void place();


public:

    //- Runtime type information
    TypeName("randomNonOverlappingInjection");


    // Constructors

        //- Construct from dictionary
        RandomNonOverlappingInjection
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        RandomNonOverlappingInjection
        (
            const RandomNonOverlappingInjection<CloudType>& im
        );

        //- Construct and return a clone
        virtual autoPtr<InjectionModel<CloudType>> clone() const
        {
            return autoPtr<InjectionModel<CloudType>>
            (
                new RandomNonOverlappingInjection<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~RandomNonOverlappingInjection() = default;


    // Member Functions

        //- The injection is instantaneous
        virtual scalar timeEnd() const;

        //- All parcels at the start of injection
        virtual label parcelsToInject(const scalar time0, const scalar time1);

        //- All volume at the start of injection
        virtual scalar volumeToInject(const scalar time0, const scalar time1);

        //- Position and cell of a parcel
        virtual void setPositionAndCell
        (
            const label parcelI,
            const label nParcels,
            const scalar time,
            vector& position,
            label& cellOwner,
            label& tetFacei,
            label& tetPti
        );

        //- Diameter and velocity of a parcel
        virtual void setProperties
        (
            const label parcelI,
            const label nParcels,
            const scalar time,
            typename CloudType::parcelType& parcel
        );

        virtual bool fullyDescribed() const
        {
            return false;
        }

        virtual bool validInjection(const label)
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "RandomNonOverlappingInjection.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
