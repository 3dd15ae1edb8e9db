/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cohesiveHardSphereWallLaw

Description
    The particle-wall collision by the impulse equations of Kosinski &
    Hoffmann (2010), with the wall a body of infinite mass and radius at
    rest: m* = m, r* = r, G0 = U (cohesiveHardSphereLaw's arithmetic with
    the wall's coefficients; the equations in src/core/collisionLaw/model.md,
    its walls beyond the paper). n is the wall's outward unit normal, from
    the particle to the wall, so the particle approaches when n.U > 0:
    - Jn = Jn,a + Jn,c, Jn,a = -m (1 + e) n.U, Jn,c from the wall's
      cohesion law (hamakerContact: the sphere-plane force A r/(6 Dc^2)
      over the Hertz time of particle against wall material);
    - slip of the contact point Gct0 = U - (n.U) n + r omega^n; sliding
      throughout when f (|Jn,a| + Jn,c) < (2/7) m |Gct0|, then
      Jt = -f (|Jn,a| + Jn,c), otherwise sticking, Jt = -(2/7) m |Gct0|
      (the slip stops: Crowe et al.'s wall relations);
    - U += J/m, omega += r (n^J)/I;
    - the wall captures the particle when Jn,c > m e n.U (Eq. 20) and,
      when sliding under tangentialCriterion paper (the pair law's), also
      by Eq. 21; a sliding particle that passes Eq. 20 only leaves still
      approaching and is collided again at once, as a pair is.

    A captured particle with deposition off is counted and stays in
    flight: it keeps the exchange's velocity less any approach to the
    wall, so that it moves along the wall. With deposition on the scheduler
    fixes it where it touched (stepCollisions: a deposit).

    Rough walls (roughness > 0): Sommerfeld's virtual wall. At each
    collision the wall's normal is tilted by gamma1 towards the particle's
    slip along the wall (in the plane of impact) and, in 3-D, by gamma2
    across it, n' = (n + tan(gamma1) t + tan(gamma2) n^t)/|...|, both from a
    normal distribution of standard deviation roughness (redrawn beyond
    90 degrees); the shadow effect redraws every tilt that turns the virtual
    wall away from the particle (n'.U <= 0: gamma1 below minus the impact
    angle). The exchange is the smooth wall's along n'; a particle it leaves
    still approaching the real wall meets another virtual wall at once (up
    to maxVirtualContacts, then its approach is mirrored). The deviates come
    from the caller's counter-based stream (normalDeviates): the scheduler
    gives each collision its own, of the particle's key and collision, so
    that serial and decomposed runs draw the same.

    The particle's own Young's modulus and Poisson ratio come from the
    cloud's constantProperties (youngsModulus, poissonsRatio); the wall's
    from the law's <law>Coeffs (E, nu). A pair law that gives the
    particles another E or nu is refused.

Usage
    In the cohesiveHardSphereCoeffs dictionary:
    \verbatim
    walls
    {
        e            0.9;            // particle-wall restitution [-], [0, 1]
        f            0.15;           // particle-wall friction [-], >= 0
        cohesion     hamakerContact; // none | hamakerContact | hertzDMT | hertzJKR | constantImpulse
        hamakerContactCoeffs { A 1e-19; E 2e11; nu 0.3; }  // A particle-wall; E, nu of the wall
        deposition   on;             // on: fixed where it touched | off
        roughness    0;              // [deg], [0, 90]; 0: smooth
        seed         1;              // of the tilts: required when a wall is rough
        patches { lowerWall { e 0.5; } }   // overrides by patch or group name
    }
    \endverbatim
    A caller, with walls that dictionary, pairCoeffs cohesiveHardSphereCoeffs,
    material the cloud's constantProperties and a wall patch's name and
    groups:
    \verbatim
    const dictionary coeffs
        (cohesiveHardSphereWallLaw::coeffsFor(walls, patchName, groups));
    const cohesiveHardSphereWallLaw law(coeffs, pairCoeffs, material);
    normalDeviates deviates(seed);      // a rough wall's tilts
    const cohesiveHardSphereWallLaw::outcome o = law.collide(p, n, &deviates);
    // p touches the wall of outward unit normal n, n.U > 0; o.captured:
    // held by the wall; o.p: the particle after the collision
    \endverbatim

SourceFiles
    cohesiveHardSphereWallLaw.C

See also
    Foam::cohesiveHardSphereLaw
    Foam::cohesionModel
    Foam::normalDeviates
    Foam::CohesiveHardSphereWallInteraction
    doc/walls.md

\*---------------------------------------------------------------------------*/

#ifndef cohesiveHardSphereWallLaw_H
#define cohesiveHardSphereWallLaw_H

#include "cohesiveHardSphereLaw.H"
#include "normalDeviates.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                  Class cohesiveHardSphereWallLaw Declaration
\*---------------------------------------------------------------------------*/

class cohesiveHardSphereWallLaw
{
public:

    // Public data types

        typedef cohesiveHardSphereLaw::sphere sphere;

        //- The result of one wall collision, repeats included
        struct outcome
        :
            public cohesiveHardSphereLaw::immovableOutcome
        {
            //- Normal of the (virtual) wall of the first exchange
            vector nWall;
        };


    // Static data

        //- Cap on the virtual walls of one rough wall collision
        static const label maxVirtualContacts = 10;


private:

    // Private data

        //- Particle-wall normal restitution [-]
        scalar e_;

        //- Particle-wall friction coefficient [-]
        scalar f_;

        //- Whether a captured particle is fixed to the wall
        bool deposition_;

        //- Eq. 21 in or out of the capture decision (the pair law's)
        cohesiveHardSphereLaw::tangentialCriterionType tangentialCriterion_;

        //- Standard deviation of the virtual wall's tilt [rad]
        scalar roughness_;

        //- Normal of the plane of a 2-D mesh, zero in 3-D
        vector planeNormal_;

        //- The particle-wall cohesion law
        autoPtr<cohesionModel> cohesion_;


    // Private Member Functions

        //- Stop where the pair law gives the particles another E or nu
        //  than material
        static void checkParticleMaterial
        (
            const dictionary& pairCoeffs,
            const dictionary& material
        );

        //- The exchanges of one contact with the plane of normal n,
        //  repeats included, without the capture's clip
        outcome exchanges(const sphere& p, const vector& n) const;

        //- Sommerfeld's virtual wall for a particle meeting the wall of
        //  normal n
        vector virtualNormal
        (
            const sphere& p,
            const vector& n,
            normalDeviates& deviates
        ) const;


public:

    // Constructors

        //- Construct from the walls coefficients (the walls dictionary,
        //  or a patch's from coeffsFor), the cohesiveHardSphereCoeffs
        //  dictionary, the particles' material (the cloud's
        //  constantProperties) and the normal of a 2-D mesh's plane (zero
        //  in 3-D)
        cohesiveHardSphereWallLaw
        (
            const dictionary& wallCoeffs,
            const dictionary& pairCoeffs,
            const dictionary& material,
            const vector& planeNormal = Zero
        );


    // Static Member Functions

        //- The keywords of a wall's coefficients (with patches: of walls,
        //  which also holds the seed)
        static wordList keywords(const bool withPatches);

        //- The coefficients of a patch of this name and these groups: the
        //  walls dictionary overridden by the entry of patches that names
        //  the patch, else by the first that names one of its groups
        static dictionary coeffsFor
        (
            const dictionary& walls,
            const word& patchName,
            const wordList& groups
        );


    // Member Functions

        scalar e() const
        {
            return e_;
        }

        scalar f() const
        {
            return f_;
        }

        const cohesionModel& cohesion() const
        {
            return *cohesion_;
        }

        //- Whether a captured particle is fixed to the wall (deposited)
        bool deposition() const
        {
            return deposition_;
        }

        //- Standard deviation of the wall's tilt [rad]; 0: smooth
        scalar roughness() const
        {
            return roughness_;
        }

        //- The whole collision of a particle touching the wall of outward
        //  unit normal n and approaching it (n.U > 0); a rough wall draws
        //  its tilts from deviates
        outcome collide
        (
            const sphere& p,
            const vector& n,
            normalDeviates* deviates = nullptr
        ) const;

        //- Normal approach speed below which Eq. 20 captures a particle of
        //  mass m and radius r [m/s]
        scalar criticalSpeed(const scalar m, const scalar r) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
