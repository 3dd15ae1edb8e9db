/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::SceneReport

Description
    What a run's scene needs of its models, said in the log and written to
    postProcessing/<cloud>/cohesiveHardSphere/<startTime>/scene: the
    numbers that decide the coupling, the collision model and the adhesion
    theory, each with the choice it decides, and a warning where the run's
    choice is outside it.

    At the first step with particles (from the cloud and the flow):
    - volume fraction (a 2-D mesh: over its depth, and the area fraction in
      its plane), particle-to-fluid mass loading (over the mesh depth, and
      over a slab one mean diameter deep): one-way coupling (a coupled
      false cloud) above a loading of 0.1 warns;
    - particle relaxation time tau_p = rho_p d^2/(18 mu), the flow's largest
      shear rate and the Stokes number on it, and deltaT/tau_p: the
      straight paths of a step need deltaT << tau_p (warns above 0.1);
    - the critical sticking speed of an equal pair of mean size, against
      the shear's approach speed (shear rate x d);
    - the Tabor parameter of the adhesion: the Hamaker (DMT) force holds
      for a rigid contact, Tabor parameter below 0.1
      (cohesionModel::maxDMTTabor); above it the contact deforms under
      adhesion (Maugis, then JKR above 5), and it warns.
    As the run goes (the log at every write, and at the end):
    - collisions per particle per step and the mean free time;
    - the share of collisions that came below their pair's critical
      sticking speed (Eq. 20 held: they stick), against none, where no
      agglomerate can form;
    - the mean normal approach speed, and the Hertz contact time at it (the
      particles' youngsModulus and poissonsRatio of the cloud's
      constantProperties) against the mean free time: a hard sphere's
      collisions are binary and instantaneous, which warns above 0.1;
    - contacts skipped by the inelastic-collapse cap, which warns;
    - pairs of particles that overlapped where they started (counted with
      initialOverlaps warn or resolve), which warns.
    The two verdicts that a scene needs a soft sphere are also judged as
    the run goes, the first step in which they hold warning at once: the
    contact time over the free time, measured over blocks of consecutive
    steps that each close with minVerdictCollisions collisions (a block
    that has not reached them in maxVerdictSteps steps is too dilute to
    judge, and starts again), and a step with contacts skipped at the cap.
    With onInvalidScene stop the run stops there, its report written.

Usage
    Made by collisionModel cohesiveHardSphere; one keyword of its
    cohesiveHardSphereCoeffs:
    \verbatim
    onInvalidScene  warn;   // warn (default) | stop: at a soft-sphere verdict
    \endverbatim
    Its caller:
    \verbatim
    SceneReport<CloudType> scene(cloud, law, coeffs, maxCollisions);
    scene.begin(nParcels, deltaT);               // each step, before its collisions
    scene.step(counts, nParcels, deltaT, file);  // after them
    scene.write(file, atEnd);                    // at a write, and at the end
    \endverbatim

SourceFiles
    SceneReport.C

See also
    Foam::CohesiveHardSphere
    Foam::cohesionModel
    doc/scene-report.md

\*---------------------------------------------------------------------------*/

#ifndef SceneReport_H
#define SceneReport_H

#include "cohesiveHardSphereLaw.H"
#include "stepCollisions.H"
#include "dictionary.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class SceneReport Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class SceneReport
{
public:

    typedef typename CloudType::parcelType parcelType;

    //- What a verdict that the scene needs a soft sphere does
    enum class invalidSceneAction { warn, stop };

    static const Enum<invalidSceneAction> invalidSceneActionNames;

    // Static data

        //- Mass loading above which one-way coupling warns
        static constexpr scalar maxOneWayLoading = 0.1;

        //- deltaT/tau_p above which the straight paths warn
        static constexpr scalar maxStepOverRelaxation = 0.1;

        //- Contact time over mean free time above which the hard sphere warns
        static constexpr scalar maxContactOverFreeTime = 0.1;

        //- Collisions that close a block of steps on which the
        //  contact-time verdict is judged as the run goes (the free time
        //  to about a tenth)
        static constexpr label minVerdictCollisions = 100;

        //- Steps after which a block without them starts again
        static constexpr label maxVerdictSteps = 100;


private:

    // Private data

        const CloudType& cloud_;

        const cohesiveHardSphereLaw& law_;

        //- onInvalidScene
        const invalidSceneAction onInvalid_;

        //- The cap on a particle's collisions in a step, which the
        //  collapse's message names
        const label maxCollisions_;

        //- The scene at the first step with particles
        dictionary scene_;

        //- Effective mass and radius of an equal pair of mean size
        scalar mEff_;
        scalar rEff_;

        //- Effective Young's modulus of the particles (0: not given)
        scalar EEff_;

        //- Over the run: steps, particle-steps, particle-seconds, counts
        label steps_;
        scalar particleSteps_;
        scalar particleTime_;
        label collisions_;
        label agglomerations_;
        label capped_;
        label initialOverlaps_;
        scalar approachSpeed_;

        //- Collisions below the pair's critical sticking speed
        label belowCritical_;

        //- The open block's steps, collisions, particle-seconds and
        //  approach speeds
        label blockSteps_;
        label blockCollisions_;
        scalar blockTime_;
        scalar blockApproach_;

        //- Steps at which the contact-time verdict, and the collapse, first
        //  held; -1 while they have not
        label contactVerdictStep_;
        label collapseStep_;


    // Private Member Functions

        //- The scene of the cloud as it is now
        void describe(const scalar deltaT);

        //- The numbers measured over the run so far
        dictionary measured() const;

        //- Hertz contact time of an equal pair of mean size at the normal
        //  approach speed; -1 without a youngsModulus or an approach
        scalar hertzTime(const scalar approach) const;

        //- Judge the step's soft-sphere verdicts: warn at the first step in
        //  which each holds, or write the report to file and stop
        void judge(const label capped, const fileName& file);

        //- Say a soft-sphere verdict that holds from this step
        void invalid(const std::string& why, const fileName& file) const;

        //- One line of the log: a number, what it decides
        static void say
        (
            const char* what,
            const scalar value,
            const char* unit,
            const std::string& verdict
        );


public:

    // Constructors

        //- Construct for a cloud, its collision law, the law's
        //  coefficients (cohesiveHardSphereCoeffs: onInvalidScene) and the
        //  cap on a particle's collisions in a step
        SceneReport
        (
            const CloudType& cloud,
            const cohesiveHardSphereLaw& law,
            const dictionary& coeffs,
            const label maxCollisions
        );


    // Member Functions

        //- At the start of a step: the first with particles (nParcels over
        //  all processors) describes the scene
        void begin(const label nParcels, const scalar deltaT);

        //- Account for one step (counts over all processors) and judge
        //  its soft-sphere verdicts; file: the report's, where a stop
        //  writes it (master)
        void step
        (
            const stepCollisions::counts& counts,
            const label nParcels,
            const scalar deltaT,
            const fileName& file
        );

        //- Print the measured numbers and write the report to file (master)
        void write(const fileName& file, const bool atEnd) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "SceneReport.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
