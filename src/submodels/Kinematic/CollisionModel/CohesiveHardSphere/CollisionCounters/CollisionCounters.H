/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::CollisionCounters

Description
    The cumulative counters of collisionModel cohesiveHardSphere:
    collisions, bounces, agglomerations, repeats (the paper's reading of
    Eq. 21), wall collisions and captures, and wall collisions by patch.
    Each step they are
    - written to postProcessing/<cloud>/cohesiveHardSphere/<startTime>/
      collisions.dat (columns: Time, collisions, bounces, agglomerations,
      repeats, wallCollisions, parcels, wallCaptures, then
      <patch>Depositions and <patch>DepositedMass for each depositing
      patch, then <patch>WallCollisions for each wall patch);
    - summarised in the log, with the step's overlapping pairs and the
      contacts left at the cap of collisions a particle and step;
    - kept in the model's output properties at each write, so that a
      restarted run continues them.

SourceFiles
    CollisionCounters.C

See also
    Foam::stepCollisions::counts

\*---------------------------------------------------------------------------*/

#ifndef CollisionCounters_H
#define CollisionCounters_H

#include "stepCollisions.H"
#include "writeFile.H"
#include "WallLaws.H"
#include "Deposits.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class CollisionCounters Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CollisionCounters
{
    // Private data

        //- The cloud
        const CloudType& cloud_;

        //- The wall laws, which name the depositing patches
        const WallLaws<CloudType>& walls_;

        //- The cap on a particle's collisions in a step, which the log
        //  names
        const label maxCollisions_;

        //- Cumulative counts
        label collisions_;
        label bounces_;
        label agglomerations_;
        label repeats_;
        label wallCollisions_;
        label wallCaptures_;

        //- Cumulative wall collisions, by patch
        labelList patchWallCollisions_;

        //- collisions.dat
        functionObjects::writeFile file_;


    // Private Member Functions

        //- The file's header (master)
        void writeHeader();


public:

    // Constructors

        //- Construct with the counts of the run this one continues, and
        //  the file's header; maxCollisions: the cap the log names
        CollisionCounters
        (
            const subModelBase& model,
            const CloudType& cloud,
            const WallLaws<CloudType>& walls,
            const label maxCollisions
        );

        //- No copy construct
        CollisionCounters(const CollisionCounters&) = delete;


    // Member Functions

        //- The folder of collisions.dat (master)
        fileName dir()
        {
            return file_.file().name().path();
        }

        //- Count the step's events, summed over processors: the log and
        //  the file (collective)
        void add
        (
            const stepCollisions::counts& step,
            const Deposits<CloudType>& deposits
        );

        //- Keep the counts in the model's properties
        void writeProperties(subModelBase& model) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "CollisionCounters.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
