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

    Every parcel is checked as it is gathered, each step: one particle
    (nParticle 1), a positive and finite diameter and density, a finite
    position, velocity and spin; a bad one stops the run, naming it
    (origProc, origId, position) and the fix. The spheres that are new
    (injected in the step, or read at the start of a case) are marked, for
    the check of initial overlaps.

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

        //- Whether no step has been gathered yet in this run
        bool firstStep_;

        //- This processor's particle counter at the last checkInjected
        //  (-1: none yet)
        mutable label checkedCount_;

        //- The particles cell by cell, for the referred cells
        labelList cellStart_;
        labelList cellOrder_;


    // Private Member Functions

        //- Stop the run on a bad particle, naming it, what is wrong and
        //  the fix
        void stop
        (
            const parcelType& p,
            const point& x,
            const std::string& what,
            const std::string& fix
        ) const;

        //- Stop on a parcel that is not one particle, a diameter or
        //  density that is not positive and finite, or a position,
        //  velocity or spin that is not finite
        void checkParcel(const parcelType& p, const point& x) const;

        //- Whether the parcel was injected in this step: its origId beyond
        //  its processor's counter at the previous step (a parcel from a
        //  processor this run does not have, a restart on fewer, was not)
        bool injected(const parcelType& p) const
        {
            return
                p.origProc() < idMark_.size()
             && p.origId() >= idMark_[p.origProc()];
        }

        //- Whether the parcel is new: injected in the step, or, in the
        //  run's first step, read at the start of a case (no older than the
        //  step: a restart's particles are older, and a case's ids may start
        //  at the counter its uniform properties give)
        bool isNew(const parcelType& p, const scalar dt) const
        {
            return injected(p) || (firstStep_ && p.age() <= dt*(1 + 1e-9));
        }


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

        //- Check the parcels this processor injected since the last call
        //  (at the first, every parcel), before the cloud moves them: a
        //  bad one would otherwise meet the forces first
        void checkInjected() const;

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
