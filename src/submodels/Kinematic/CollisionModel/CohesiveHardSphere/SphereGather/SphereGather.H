/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::SphereGather

Description
    This processor's particles as the step's spheres (stepSpheres), after
    the cloud's linear track: each parcel at the start of its straight path
    over the step, x - U dt, with its key (origProc, origId), and the
    periodic images of an undecomposed run from InteractionLists alone.

    Every parcel must be one particle (nParticle 1), and a non-finite
    position or velocity stops the run.

    A parcel injected in the step, which v1912 moves in its injection and
    again with the cloud, is first moved back by that second move
    (undoInjectionMove), so that its path too is the step's; each
    processor's particle counter at the previous step tells the new
    parcels.

SourceFiles
    SphereGather.C

See also
    Foam::stepSpheres
    Foam::CohesiveHardSphere

\*---------------------------------------------------------------------------*/

#ifndef SphereGather_H
#define SphereGather_H

#include "stepSpheres.H"
#include "tetPositions.H"
#include "ParcelMover.H"
#include "InteractionLists.H"
#include "CohesiveHardSphereWallInteraction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class SphereGather Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SphereGather
{
public:

    typedef typename CloudType::parcelType parcelType;

    typedef CohesiveHardSphereWallInteraction
    <
        typename CloudType::kinematicCloudType
    > wallInteraction;


private:

    // Private data

        //- The cloud
        CloudType& cloud_;

        //- Moves parcels back
        ParcelMover<CloudType>& mover_;

        //- The parcels' positions from their barycentric coordinates
        const tetPositions positions_;

        //- This processor's particles of the step, in the cloud's order,
        //  and their keys (after the step, the parcels are only the next
        //  gather's guess of where to prefetch: some may be gone)
        DynamicList<parcelType*> parcels_;
        DynamicList<labelPair> keysBefore_;

        //- Each processor's particle counter (particle::particleCount_) at
        //  the end of the previous step: parcels of a higher origId are new
        labelList idMark_;

        //- The particles cell by cell, for the referred cells
        labelList cellStart_;
        labelList cellOrder_;


    // Private Member Functions

        //- Stop on parcels of more than one particle
        void checkParcel(const parcelType& p) const;


public:

    // Constructors

        //- Construct for the cloud and the mover of its parcels
        SphereGather(CloudType& cloud, ParcelMover<CloudType>& mover);

        //- No copy construct
        SphereGather(const SphereGather&) = delete;


    // Member Functions

        //- This processor's particles of the last gather, in its order
        parcelType& parcel(const label i) const
        {
            return *parcels_[i];
        }

        //- Their keys
        const DynamicList<labelPair>& keysBefore() const
        {
            return keysBefore_;
        }

        //- Remember each processor's particle counter (collective)
        void markParticleIds();

        //- Move the parcels injected in this step back by the cloud's move
        //  after their injection's (U dt), to where their injection alone
        //  took them, with their age (collective)
        void undoInjectionMove(const scalar dt);

        //- This processor's particles as spheres at the start of their
        //  paths, into lists with room for nSpheres; undecomposed, the
        //  tracking's wall hits (handOff, may be null) are undone in them.
        //  checkPositions: compare each position with particle::position()
        void gather
        (
            const label nSpheres,
            stepSpheres& spheres,
            wallInteraction* handOff,
            const bool checkPositions
        );

        //- Undecomposed: the periodic images of the spheres, from the
        //  lists alone
        void referImages
        (
            const InteractionLists<parcelType>& il,
            stepSpheres& spheres
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SphereGather.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
