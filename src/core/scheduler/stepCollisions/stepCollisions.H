/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::stepCollisions

Description
    Every contact of one time step, in time order: the hard-sphere event
    scheme within a step of length deltaT. Its spheres, their paths and the
    queue of their contacts are a stepPaths; this class collides them.

    The earliest contact of all is collided by the cohesiveHardSphereLaw,
    the two spheres' later contacts are solved again, and so on to the end
    of the step. A sphere may therefore collide several times in one step,
    also with an agglomerate formed earlier in the step, and no contact is
    missed however far the spheres move per step.

    A wall face's wall law (cohesiveHardSphereWallLaw) decides the outcome
    of a wall contact, in the frame of the wall's surface (which may slide
    along its plane); a face without one rebounds the sphere smoothly with
    restitution 1, keeping its spin (Kosinski & Hoffmann, Section 7).

    Deposits are immovable spheres: given ones (fixed in earlier steps) and
    those a wall law with deposition on fixes where they touched, at rest.
    A sphere meets a deposit as an immovable body (the pair law's
    collideFixed) and is fixed onto it when captured, a deposit of the same
    patch; deposits never move.

    The given spheres are the whole cloud: a decomposed run gathers every
    processor's spheres into one run (CohesiveHardSphere).

    Pairs that overlap when found are collided at once if approaching, and
    left to separate otherwise; likewise a sphere overlapping a wall. No
    sphere collides more than maxCollisionsPerStep times in a step (the
    keyword of cohesiveHardSphereCoeffs): the cap bounds the cost of an
    inelastic collapse, where persistent contacts would be collided without
    end, and its skipped contacts are counted.

    For tests, logTo() records each step's collisions in order and the
    pairs the broad phase offers at the start (Test-stepCollisions); off by
    default.

SourceFiles
    stepCollisions.C

\*---------------------------------------------------------------------------*/

#ifndef stepCollisions_H
#define stepCollisions_H

#include "stepPaths.H"
#include "cohesiveHardSphereWallLaw.H"
#include "PtrList.H"
#include "Map.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class stepCollisions Declaration
\*---------------------------------------------------------------------------*/

class stepCollisions
:
    public stepPaths
{
public:

    // Public data types

        //- Counts of one step
        struct counts
        {
            label collisions = 0;
            label bounces = 0;
            label agglomerations = 0;
            label repeats = 0;
            label wallCollisions = 0;

            //- Wall collisions by the index of the face's patch
            Map<label> patchWallCollisions;

            //- Wall collisions that the wall law captured
            label wallCaptures = 0;

            //- Immediate re-collisions with walls
            label wallRepeats = 0;

            //- Collisions with deposits
            label depositCollisions = 0;

            //- Spheres fixed as deposits, and their mass [kg]
            label depositions = 0;
            scalar depositedMass = 0;

            //- Collisions of pairs that overlapped when found
            label overlapping = 0;

            //- Contacts skipped because a sphere reached the cap
            label capped = 0;

            //- Sum of the collisions' normal approach speeds n.G0 [m/s]
            scalar approachSpeed = 0;

            //- Collisions that came below the pair's critical sticking
            //  speed (Eq. 20 held)
            label belowCritical = 0;

            //- Pairs that overlapped where they started (the cloud's check
            //  before the events, initialOverlaps)
            label initialOverlaps = 0;
        };

        //- One collision of the step, as logged
        struct eventRecord
        {
            scalar time;
            label a;
            label b;                // -1 for a wall
            label wall;             // -1 for a pair
            bool agglomerated;
        };

        //- What a step did, for tests (logTo): its collisions in order
        //  and the start's candidate pairs
        struct stepLog
        {
            DynamicList<eventRecord> events;
            DynamicList<candidate> candidates;
        };


    // Static Member Functions

        //- The cap on the collisions of one sphere in one step: the
        //  keyword maxCollisionsPerStep of coeffs, [1, 1e6], or its default
        static label maxCollisionsPerStep(const dictionary& coeffs);

        //- Its default
        static const label defaultMaxCollisionsPerStep;


private:

    // Private data

        const cohesiveHardSphereLaw& law_;

        //- The wall laws the wall faces refer to
        const PtrList<cohesiveHardSphereWallLaw>& wallLaws_;

        //- The seed of the rough walls' deviates
        label roughnessSeed_;

        //- Cap on the collisions of one sphere in one step
        label maxCollisions_;

        //- Index of the step being run
        label stepIndex_;

        //- Counts of the step's events
        counts counts_;

        //- Where the steps are logged (nullptr: not logged)
        stepLog* log_;


    // Private Member Functions

        //- Fix sphere a where it is at t, a deposit of the patch, counted
        void deposit(const label a, const scalar t, const label patch);

        //- Whether sphere a has had its collisions of the step (then
        //  counted as capped)
        bool capped(const label a);

        void collideFixed(const event& ev);

        void collidePair(const event& ev);

        void collideWall(const event& ev);


public:

    // Constructors

        //- Construct for a law, the walls, their laws, the seed of the
        //  rough walls' deviates and the cap on a sphere's collisions in a
        //  step; run() takes the spheres of each step (the lists are kept
        //  for their storage)
        stepCollisions
        (
            const cohesiveHardSphereLaw& law,
            const wallSource& source,
            const PtrList<cohesiveHardSphereWallLaw>& wallLaws,
            const label roughnessSeed,
            const label maxCollisions = defaultMaxCollisionsPerStep
        );


    // Member Functions

        //- Process every contact of a step of length deltaT, the run's
        //  step stepIndex (whose rough walls' deviates it keys), for the
        //  spheres at its start, their keys and the images of some of
        //  them. Takes the storage of
        //  start and keys in exchange for its own (their contents are then
        //  undefined), so that no step copies them.
        void run
        (
            const scalar deltaT,
            const label stepIndex,
            DynamicList<sphere>& start,
            DynamicList<labelPair>& keys,
            const UList<image>& images,
            const UList<sphere>& deposits = UList<sphere>(),
            const labelUList& depositPatches = labelUList()
        );

        //- Log the following steps in log (nullptr, the default: none);
        //  each run() clears it first
        void logTo(stepLog* log)
        {
            log_ = log;
        }

        const counts& stepCounts() const
        {
            return counts_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
