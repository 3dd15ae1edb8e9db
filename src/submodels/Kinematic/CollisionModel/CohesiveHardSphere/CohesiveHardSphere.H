/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::CohesiveHardSphere

Group
    grpLagrangianIntermediateCollisionSubModels

Description
    Cohesive hard-sphere collision model with agglomeration (Kosinski &
    Hoffmann, Chem. Eng. Sci. 65 (2010) 3231-3239) for colliding kinematic
    clouds (icoUncoupledKinematicParcelFoam, DPMFoam).

    After each step's tracking, every contact of the step is found and
    collided in time order by the cohesiveHardSphereLaw, each particle
    moving in a straight line over the step: particles may collide several
    times in one step and no contact is missed however far they move.
    Colliding particles bounce or, where the law says so, merge into an
    agglomerate that replaces them in the cloud. Periodic images across
    cyclic patches are met.

    Walls: a particle's surface touches a wall face, and the wall law of
    its patch (the walls sub-dictionary, with per-patch overrides) decides
    the outcome: bounce, or capture as a deposit that stays fixed and is
    met and grown on by later particles. Without a walls dictionary the
    walls are smooth and elastic, as in the paper.

    Decomposed runs give the serial run's events on every decomposition.
    After every step the parcel and mass books are checked over all
    processors; when they do not hold the run stops, naming the particles.

    Output:
    - postProcessing/<cloud>/cohesiveHardSphere/<startTime>/collisions.dat:
      cumulative collisions, bounces, agglomerations, repeats, wall
      collisions and captures (by patch), deposits; a summary each step in
      the log; the counts kept in the cloud's output properties, so that a
      restarted run continues them;
    - deposits.dat beside it, with deposition on;
    - the scene report (scene beside it, and the log): what the scene
      needs of its models;
    - profiling (profiling { active true; } in system/controlDict): the
      phases cohesiveHardSphere::gather, refer, events, scatter, apply and
      counters.

Usage
    In constant/kinematicCloudProperties, with libs ("libcohesiveHardSphere.so")
    in system/controlDict:
    \verbatim
    subModels
    {
        collisionModel  cohesiveHardSphere;

        cohesiveHardSphereCoeffs
        {
            e                    0.9;
            f                    0.15;
            tangentialCriterion  paper;
            agglomerateInertia   paper;
            agglomeration        on;
            cohesion             hamakerContact;
            hamakerContactCoeffs { A 1e-19; E 7e10; nu 0.16; }
            initialOverlaps      warn;      // optional: error | warn | resolve
            walls                                   // optional
            {
                e           0.9;
                f           0.15;
                cohesion    hamakerContact;
                hamakerContactCoeffs { A 1e-19; E 2e11; nu 0.3; }
                deposition  off;
                roughness   0;
                patches { lowerWall { e 0.5; } }    // optional
            }
        }
        patchInteractionModel cohesiveHardSphere;  // with walls
    }
    \endverbatim

    Restrictions: a transient cloud; every parcel one particle
    (parcelBasisType fixed, nParticle 1), with a positive, finite diameter
    and density and a finite position, velocity and spin (checked as the
    particles are gathered, each step: a bad one stops the run, naming it);
    with a walls dictionary, patchInteractionModel cohesiveHardSphere. The
    debug switch at 2 compares every gathered position with
    particle::position().

    Particles that overlap where they start (a pair of which one is new:
    injected in the step, or read at the start of a case, compared where
    the model starts their straight paths, at the later appearance) are,
    by initialOverlaps: error: listed, and the run stops; warn (the
    default): counted in the log and the scene report, and collided as
    they are; resolve: moved apart along their centre lines to contact,
    each pair's centre of mass kept, and how far each moved said in the
    log. Coincident centres stop the run in every mode; agglomerates that
    grow into a neighbour within a step are no initial overlap. (warn is
    the default: where paths bend within a step, deltaT comparable to the
    particles' relaxation time, particles injected apart can start their
    straight paths overlapping, which error would stop.)

SourceFiles
    CohesiveHardSphere.C

See also
    Foam::cohesiveHardSphereLaw
    Foam::cohesiveHardSphereWallLaw
    Foam::stepCollisions
    Foam::CohesiveHardSphereWallInteraction
    Foam::AgglomerateInjector
    Foam::SceneReport
    doc/cloud-model.md

\*---------------------------------------------------------------------------*/

#ifndef CohesiveHardSphere_H
#define CohesiveHardSphere_H

#include "CollisionModel.H"
#include "cohesiveHardSphereLaw.H"
#include "stepCollisions.H"
#include "stepSpheres.H"
#include "initialOverlapHandling.H"
#include "stepOutcome.H"
#include "periodicTranslations.H"
#include "ParcelMover.H"
#include "AgglomerateInjector.H"
#include "SphereGather.H"
#include "DecomposedExchange.H"
#include "WallLaws.H"
#include "WallFaces.H"
#include "ReferralRange.H"
#include "Deposits.H"
#include "StepBooks.H"
#include "TrackingBooks.H"
#include "CollisionCounters.H"
#include "SceneReport.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class CohesiveHardSphere Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class CohesiveHardSphere
:
    public CollisionModel<CloudType>
{
public:

    typedef typename CloudType::parcelType parcelType;


private:

    typedef typename SphereGather<CloudType>::wallInteraction wallInteraction;


    // Private data

        //- The collision law
        const cohesiveHardSphereLaw law_;

        //- maxCollisionsPerStep: the cap on a particle's collisions in a
        //  step, which the events apply and the counters and report name
        const label maxCollisions_;

        //- What to do with particles that overlap where they start
        const initialOverlapHandling initialOverlaps_;

        //- The patch interaction model that hands the tracking's wall hits
        //  to this model (null when another is selected)
        wallInteraction* handOff_;

        //- The wall laws, by patch
        WallLaws<CloudType> wallLaws_;

        //- Moves collided parcels and new agglomerates
        ParcelMover<CloudType> mover_;

        //- Puts agglomerates into the cloud
        AgglomerateInjector<CloudType> injector_;

        //- Translations onto the periodic images
        const periodicTranslations periods_;

        //- The step's spheres (kept between steps for their storage)
        stepSpheres spheres_;

        //- This processor's particles as the step's spheres
        SphereGather<CloudType> gather_;

        //- The wall faces near each sphere
        WallFaces<CloudType> walls_;

        //- InteractionLists and their range
        ReferralRange<CloudType> range_;

        //- A decomposed run's spheres between processors and master
        DecomposedExchange<CloudType> exchange_;

        //- The step's events (run on the master of a decomposed run)
        autoPtr<stepCollisions> step_;

        //- What the step does to each processor's particles
        List<stepOutcome> outcomes_;

        //- Deposits, on every processor
        Deposits<CloudType> deposits_;

        //- The step's parcel and mass books
        StepBooks<CloudType> books_;

        //- The parcel books of the tracking between steps
        TrackingBooks<CloudType> trackingBooks_;

        //- The cumulative counters
        CollisionCounters<CloudType> counters_;

        //- What the scene needs of its models (log, and a scene file beside
        //  collisions.dat)
        SceneReport<CloudType> scene_;


    // Private Member Functions

        //- Stop where the model cannot serve
        void checkCase() const;

        //- (Re)build the lists if the step's reach exceeds their range
        void updateRange(const scalar rMax, const scalar UMax, const scalar dt);

        //- Run the step on the spheres and sort what it does by processor
        stepCollisions::counts runStep(const scalar dt);

        //- Apply this processor's outcome: parcels changed, moved,
        //  injected and removed; the occupancy mended (phase: apply)
        void apply(const stepOutcome& outcome);


    // Phases of a step, in the order collide() runs them; each is the
    // profiling trigger cohesiveHardSphere::<phase>

        //- Gather: parcels injected in the step moved back, the first
        //  interaction lists built, the spheres gathered, the books opened
        void gatherPhase(const scalar dt);

        //- Refer: the interaction lists rebuilt if the step's reach grew,
        //  the periodic images (decomposed: the referred particles and
        //  every processor's spheres on the master); false when there is
        //  no particle on any processor
        bool referPhase(const scalar dt);

        //- Events: the step's collisions in time order (the master's, in
        //  a decomposed run)
        stepCollisions::counts eventsPhase(const scalar dt);

        //- Counters: the counts summed over processors, deposits added,
        //  the books checked, the counters and the scene report written
        void countersPhase(stepCollisions::counts& counts, const scalar dt);


public:

    //- Runtime type information
    TypeName("cohesiveHardSphere");


    // Constructors

        //- Construct from dictionary
        CohesiveHardSphere(const dictionary& dict, CloudType& owner);

        //- No copy construct: the cloud never copies its collision model
        CohesiveHardSphere(const CohesiveHardSphere<CloudType>&) = delete;

        //- Clone: not implemented (the cloud never clones it)
        virtual autoPtr<CollisionModel<CloudType>> clone() const
        {
            NotImplemented;
            return nullptr;
        }


    //- Destructor
    virtual ~CohesiveHardSphere() = default;


    // Member Functions

        //- Hard spheres need no sub-cycles. The cloud asks before it moves
        //  the parcels, after the step's injection: the one call there is,
        //  so the new parcels are checked here, before forces meet them
        virtual label nSubCycles() const
        {
            gather_.checkInjected();
            return 1;
        }

        //- Collide every contact of the step, in time order
        virtual void collide();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "CohesiveHardSphere.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
