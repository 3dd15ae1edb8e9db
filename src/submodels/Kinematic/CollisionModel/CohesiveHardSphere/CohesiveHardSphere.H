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

    After each step's linear track, every contact of the step is found and
    collided in time order (stepCollisions) by the cohesiveHardSphereLaw:
    - each particle is taken to have moved in a straight line at its
      velocity over the step, from x - U dt to x; a parcel injected in the
      step, which v1912 moves in its injection and again with the cloud,
      is first moved back by that second move (undoInjectionMove), so that
      its path too is the step's;
    - candidates are the particles whose swept paths can meet
      (sweptBoxGrid); OpenFOAM's InteractionLists, built for a range of
      twice the largest radius plus four times the largest displacement per
      step (with 50% headroom on the radii and on the particles' paths
      beyond the fluid's, 20% on the paths the fluid's largest speed
      bounds; grown when needed), refer the periodic images
      of particles across cyclic patches and the wall faces near each cell,
      those beyond cyclic and processor patches included (once the wall
      lists are taken from them, only the particles' referral is kept: the
      cell pairs, for a cell-pair search this model does not do, and the
      wall-face lists are freed after each build);
    - particles that collided are moved by OpenFOAM's tracking to where
      their new paths end (ParcelMover); agglomerates replace their parents
      as new parcels (AgglomerateInjector);
    - walls: a particle's surface, not its centre, touches a wall face, and
      the wall law of its patch (cohesiveHardSphereWallLaw, from the walls
      sub-dictionary and its per-patch overrides) decides the outcome;
      without a walls dictionary the walls are smooth and elastic, as in
      the paper. A particle that moves more than its radius towards a wall
      in one step reaches it with its centre in the cloud's own tracking
      first: patchInteractionModel cohesiveHardSphere hands that hit back
      (CohesiveHardSphereWallInteraction), so that the same law acts at
      the true contact; with a walls dictionary any other
      patchInteractionModel is refused. (Without one, standardWallInteraction
      rebound with e = 1 and mu = 0 is the smooth wall at the centre.)
    - deposits: with deposition on, a captured particle is fixed where it
      touched and leaves the cloud; deposits are kept on every processor
      and in the output properties, met as immovable spheres and grown on,
      listed in deposits.dat and counted per patch in collisions.dat.

    A decomposed run collides the whole cloud in one event sequence: every
    processor sends its particles, the wall faces near them and the
    periodic images InteractionLists refers to it to the master, which runs
    the step as a serial run would and returns to each processor the new
    states of its particles and the agglomerates whose parent of the
    smallest key it holds. Chains of events across processors, walls beside
    processor patches and corners of periodic boxes are then the serial
    ones on every decomposition; the events are serial, the tracking stays
    parallel.

    After every step the parcel and mass books are checked over all
    processors (parcels after = parcels before - agglomerations, mass to
    1e-12); when they do not hold the run stops, naming the step, the
    processors and the particles (origProc, origId) missing or duplicated.

    Every parcel must be one particle (parcelBasisType fixed, nParticle 1).

    A step runs as named phases: gather, refer, events, scatter (decomposed
    runs), apply, counters; OpenFOAM's profiling times each as
    cohesiveHardSphere::<phase> (\c profiling { active true; } in
    system/controlDict, written to <time>/uniform/profiling). The debug
    switch at 2 compares every gathered position with particle::position().

    Cumulative counts of collisions, bounces, agglomerations, repeats (the
    paper reading of Eq. 21) and wall collisions (also by wall patch, the
    last columns) are written every step to
    postProcessing/<cloud>/cohesiveHardSphere/<startTime>/collisions.dat,
    summarised in the log and kept in the cloud's output properties, so a
    restarted run continues them.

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

SourceFiles
    CohesiveHardSphere.C

\*---------------------------------------------------------------------------*/

#ifndef CohesiveHardSphere_H
#define CohesiveHardSphere_H

#include "CollisionModel.H"
#include "InteractionLists.H"
#include "writeFile.H"
#include "cohesiveHardSphereLaw.H"
#include "cohesiveHardSphereWallLaw.H"
#include "CohesiveHardSphereWallInteraction.H"
#include "stepCollisions.H"
#include "clearWithRoom.H"
#include "periodicTranslations.H"
#include "tetPositions.H"
#include "AgglomerateInjector.H"
#include "ParcelMover.H"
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

    // Private data types

        typedef stepCollisions::sphere sphere;

        typedef CohesiveHardSphereWallInteraction
        <
            typename CloudType::kinematicCloudType
        > wallInteraction;

        //- Wall faces near the step's spheres, by processor and cell
        class cellWallFaces;

        //- The step's given spheres: on a processor its own, on the master
        //  of a decomposed run every processor's, one block a processor
        struct stepInput
        {
            //- Spheres at the start of their straight paths, their keys
            //  and where the tracking left them
            DynamicList<sphere> spheres;
            DynamicList<labelPair> keys;
            DynamicList<point> xEnd;

            //- Processor and cell of each sphere
            DynamicList<label> procOf;
            DynamicList<label> cellOf;

            //- Periodic images
            DynamicList<stepCollisions::image> images;

            //- Of this processor's spheres, found as they are gathered:
            //  their mass, largest radius and largest speed
            scalar mass;
            scalar rMax;
            scalar UMax;

            //- Index of the first sphere of each processor, and the total
            labelList offsets;

            //- Empty, with room for nSpheres
            void clear(const label nSpheres);
        };

        //- What the step does to one processor's particles
        struct stepOutcome
        {
            //- Parents of agglomerates (indices of the processor's spheres)
            DynamicList<label> removed;

            //- Particles that collided: new velocity and spin, and the move
            //  to where the new path ends
            DynamicList<label> moved;
            DynamicList<vector> U;
            DynamicList<vector> omega;
            DynamicList<vector> displacement;

            //- Agglomerates to inject at a parent, and the move from there
            //  to the agglomerate's centre
            DynamicList<sphere> agglomerates;
            DynamicList<label> parent;
            DynamicList<vector> toCentre;

            void clear();
        };

        //- The books of the step's start, over all processors
        struct books
        {
            label parcels;
            scalar mass;
        };


    // Private data

        //- The collision law
        const cohesiveHardSphereLaw law_;

        //- The wall laws (none without a walls dictionary) and the law of
        //  each patch (-1: smooth and elastic)
        PtrList<cohesiveHardSphereWallLaw> wallLaws_;
        labelList patchLaw_;

        //- The patch interaction model that hands the tracking's wall hits
        //  to this model (null when another is selected)
        wallInteraction* handOff_;

        //- Given spheres whose paths the tracking reflected at a wall
        boolList handedOff_;

        //- The rough walls' deviates (null without rough walls)
        autoPtr<normalDeviates> deviates_;

        //- Deposits, on every processor: spheres fixed to the walls (and
        //  to each other), and the patch each grew on
        DynamicList<sphere> deposits_;
        DynamicList<label> depositPatch_;

        //- The step's new deposits and when in the step they were fixed
        DynamicList<sphere> newDeposits_;
        DynamicList<label> newDepositPatch_;
        DynamicList<scalar> newDepositTime_;

        //- Cumulative depositions and deposited mass, by patch
        labelList patchDepositions_;
        scalarList patchDepositedMass_;

        //- Cumulative wall collisions, by patch
        labelList patchWallCollisions_;

        //- postProcessing/.../deposits.dat: time, patch, position, diameter
        autoPtr<OFstream> depositsFile_;

        //- Moves collided parcels and new agglomerates
        ParcelMover<CloudType> mover_;

        //- Puts agglomerates into the cloud
        AgglomerateInjector<CloudType> injector_;

        //- Translations onto the periodic images
        const periodicTranslations periods_;

        //- The parcels' positions from their barycentric coordinates
        const tetPositions positions_;

        //- Direct and referred neighbour cells, built on first need
        autoPtr<InteractionLists<parcelType>> il_;

        //- The range il_ was built for [m]
        scalar range_;

        //- Wall faces of this processor's mesh
        List<stepCollisions::wallFace> meshWalls_;

        //- Index in meshWalls_ of a wall face of the mesh
        Map<label> wallOfFace_;

        //- The wall faces the step's spheres may touch, those in range
        //  of each cell of each processor (indices into stepWalls_), and
        //  their runs of nearly one plane
        List<stepCollisions::wallFace> stepWalls_;
        List<labelListList> stepCellWalls_;
        List<List<List<stepCollisions::wallPlane>>> stepCellPlanes_;

        //- This processor's particles of the step, in the cloud's order,
        //  and their keys (after the step, the parcels are only the next
        //  gather's guess of where to prefetch: some may be gone)
        DynamicList<parcelType*> parcels_;
        DynamicList<labelPair> keysBefore_;

        //- The step's spheres (kept between steps for their storage)
        stepInput input_;

        //- Particles referred to this processor: keys and positions
        DynamicList<labelPair> seenKeys_;
        DynamicList<point> seenAt_;

        //- This processor's particles in the cells it refers to others
        DynamicList<label> exported_;

        //- The particles cell by cell, for the referred cells
        labelList cellStart_;
        labelList cellOrder_;

        //- The walls near each sphere, and the step's events (run on the
        //  master of a decomposed run)
        autoPtr<cellWallFaces> wallSource_;
        autoPtr<stepCollisions> step_;

        //- What the step does to each processor's particles
        List<stepOutcome> outcomes_;

        //- Keys of the given spheres the step merged (master), and of the
        //  parcels this processor injected
        DynamicList<labelPair> mergedKeys_;
        DynamicList<labelPair> injectedKeys_;

        //- Masses of the parcels this processor removed and injected in
        //  the step, as the parcels give them
        DynamicList<scalar> removedMass_;
        DynamicList<scalar> injectedMass_;

        //- Each processor's particle counter (particle::particleCount_) at
        //  the end of the previous step: parcels of a higher origId are new
        labelList idMark_;

        //- Cumulative counts
        label collisions_;
        label bounces_;
        label agglomerations_;
        label repeats_;
        label wallCollisions_;
        label wallCaptures_;

        //- postProcessing/<cloud>/cohesiveHardSphere/<startTime>/collisions.dat
        functionObjects::writeFile file_;

        //- What the scene needs of its models (log, and a scene file beside
        //  collisions.dat)
        SceneReport<CloudType> scene_;


    // Private Member Functions

        //- Stop where the model cannot serve
        void checkCase() const;

        //- Stop on parcels of more than one particle
        void checkParcel(const parcelType& p) const;

        //- The wall laws of the walls dictionary, and of each wall patch
        void readWalls();

        //- The wall faces of the mesh
        void collectMeshWalls();

        //- Undo the reflections of the tracking's wall hits (keys, step
        //  fractions, planes) in the step's spheres, so that their straight
        //  paths are the unobstructed ones
        void unMirror
        (
            const UList<labelPair>& keys,
            const UList<scalar>& fractions,
            const UList<point>& points,
            const UList<vector>& normals,
            const scalar dt
        );

        //- Build il_ for at least this range, and the wall lists from it
        void buildInteractionLists(const scalar range);

        //- (Re)build il_ if the step's reach exceeds its range, from the
        //  largest radius and speed on this processor
        void updateInteractionLists(scalar rMax, scalar UMax, const scalar dt);

        //- The wall faces in range of this processor's cells: its own and
        //  those InteractionLists refers (beyond cyclic and processor
        //  patches, in this processor's frame)
        void localWalls
        (
            List<stepCollisions::wallFace>& walls,
            labelListList& cellWalls
        ) const;

        //- Gather every processor's walls on the master
        void gatherWalls
        (
            const List<stepCollisions::wallFace>& walls,
            const labelListList& cellWalls
        );

        //- Move the parcels injected in this step back by the cloud's
        //  move after their injection's (U dt), to where their injection
        //  alone took them, with their age
        void undoInjectionMove(const scalar dt);

        //- Remember each processor's particle counter (idMark_)
        void markParticleIds();

        //- This processor's particles as spheres at the start of their
        //  paths, in lists with room for nSpheres (the master's take
        //  every processor's)
        void gather(const label nSpheres);

        //- Undecomposed: the periodic images, from the lists alone
        void referImages();

        //- Decomposed: the particles InteractionLists refers to this
        //  processor, to be made images of on the master
        void referParticles();

        //- Decomposed: every processor's spheres (nSpheres in all) on the
        //  master, and the images from what each was referred
        void gatherSpheres(const label nSpheres);

        //- Run the step on input_ and sort what it does by processor; the
        //  scheduler's sphere and key storage then returns to input_
        stepCollisions::counts runStep(const scalar dt);

        //- Decomposed: each processor's outcome from the master
        //  (phase: scatter)
        void scatterOutcomes();

        //- Apply this processor's outcome: parcels changed, moved,
        //  injected and removed; the occupancy mended (phase: apply)
        void apply(const stepOutcome& outcome);

        //- Add the step's new deposits on every processor, and list them
        void addDeposits(const scalar dt);

        //- Deposits of the run this one continues
        void readDeposits();

        //- Wall patches whose law deposits
        labelList depositingPatches() const;

        //- The wall patches
        labelList wallPatches() const;

        //- Stop when the step's parcel and mass books do not hold: the
        //  parcels after against those before less the agglomerations,
        //  the mass after (before, less the parcels removed, plus those
        //  injected) against the mass before
        void checkBooks
        (
            const label nBefore,
            const scalar massBefore,
            const label agglomerations,
            const label depositions,
            const scalar depositedMass
        );

        //- Write the counters: file, log, output properties
        void writeCounts(const stepCollisions::counts& step);


    // Phases of a step, in the order collide() runs them; each is the
    // profiling trigger cohesiveHardSphere::<phase>

        //- Gather: parcels injected in the step moved back, the first
        //  interaction lists built, the spheres gathered, the books before
        //  the step
        books gatherPhase(const scalar dt);

        //- Refer: the interaction lists rebuilt if the step's reach grew,
        //  the periodic images (decomposed: the referred particles and
        //  every processor's spheres on the master); false when there is
        //  no particle on any processor (nParcels: all processors')
        bool referPhase(const scalar dt, const label nParcels);

        //- Events: the step's collisions in time order (the master's, in
        //  a decomposed run)
        stepCollisions::counts eventsPhase(const scalar dt);

        //- Counters: the counts summed over processors, deposits added,
        //  the books checked, the counters and the scene report written
        void countersPhase
        (
            stepCollisions::counts& counts,
            const books& before,
            const scalar dt
        );


public:

    //- Runtime type information
    TypeName("cohesiveHardSphere");


    // Constructors

        //- Construct from dictionary
        CohesiveHardSphere(const dictionary& dict, CloudType& owner);

        //- Construct copy: not implemented (the cloud never copies it)
        CohesiveHardSphere(const CohesiveHardSphere<CloudType>& cm);

        //- Construct and return a clone
        virtual autoPtr<CollisionModel<CloudType>> clone() const
        {
            return autoPtr<CollisionModel<CloudType>>
            (
                new CohesiveHardSphere<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~CohesiveHardSphere() = default;


    // Member Functions

        //- Hard spheres need no sub-cycles
        virtual label nSubCycles() const
        {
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
