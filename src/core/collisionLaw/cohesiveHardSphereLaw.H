/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cohesiveHardSphereLaw

Description
    The collision law of Kosinski & Hoffmann, "An extension of the
    hard-sphere particle-particle collision model to study agglomeration",
    Chem. Eng. Sci. 65 (2010) 3231-3239: impulse arithmetic on two spheres
    in contact, and nothing of clouds. Its equations, and the readings of
    the paper settled here, are stated in src/core/collisionLaw/model.md.

    Particle 1 receives the impulse J = Jn n + Jt t, particle 2 receives -J;
    n points from 1 to 2 and G0 = v1 - v2, so the pair approaches when
    n.G0 > 0. Equation numbers are the paper's:
    - Jn = Jn,a + Jn,c, Jn,a = -m*(1 + e) n.G0 (Eqs. 4, 5), Jn,c from the
      selected cohesionModel;
    - slip of the contact point Gct0 (Eq. 10), t = Gct0/|Gct0|;
    - sliding throughout when f(|Jn,a| + Jn,c) < (2/7) m*|Gct0|, then
      Jt = -f(|Jn,a| + Jn,c) (Eq. 7); otherwise sliding stops and
      Jt = -(2/7) m*|Gct0| (Eq. 13); no slip sticks with Jt = 0;
    - agglomeration when Jn,c > m* e n.G0 (Eq. 20) and, when sliding and
      tangentialCriterion is paper, Jt < Jtl = -m* t.G0 (Eq. 21, signed);
    - the agglomerate (Eqs. 22-27) replaces both: one sphere of the summed
      volume at the centre of mass, with the momentum of the pair and
      angular velocity from the angular momentum about the centre of mass,
      by the dumbbell's inertia across the tie-line (Eq. 26, paper) or by
      its full inertia tensor (tensor).

    A sliding pair that passes Eq. 20 but not Eq. 21 leaves still
    approaching, n.G = -e n.G0 + Jn,c/m* > 0: it is still in contact and is
    collided again at once, until it separates or agglomerates (Eq. 20 alone
    decides once it sticks). These repeats are counted; after maxRepeats
    the pair is agglomerated (only friction-free sliding gets there).
    With agglomeration off every collision is one exchange and bounces.

Usage
    In the cohesiveHardSphereCoeffs dictionary:
    \verbatim
    e                    0.9;       // normal restitution [-], in [0, 1]
    f                    0.15;      // dynamic friction coefficient [-], >= 0
    tangentialCriterion  paper;     // paper: Eq. 21 as printed | none: Eq. 20 alone
    agglomerateInertia   paper;     // paper: Eq. 26 scalar | tensor: 3-D dumbbell
    agglomeration        on;        // off: every collision bounces
    cohesion             hamakerContact;   // none | hamakerContact | hertzDMT | hertzJKR | constantImpulse
    hamakerContactCoeffs { A 1e-19; E 7e10; nu 0.16; Dc 2e-10; Ct 1.43; }
    hertzDMTCoeffs { A 1e-19; E 7e10; nu 0.16; Dc 2e-10; }
    constantImpulseCoeffs { Jnc 1e-14; }
    \endverbatim
    A caller, with coeffs that dictionary:
    \verbatim
    const cohesiveHardSphereLaw law(coeffs);
    const cohesiveHardSphereLaw::sphere p1{m1, r1, x1, U1, omega1};
    const cohesiveHardSphereLaw::sphere p2{m2, r2, x2, U2, omega2};
    const cohesiveHardSphereLaw::outcome o = law.collide(p1, p2);
    // p1, p2 touching and approaching; o.agglomerated: o.agglomerate
    // replaces both, else o.p1, o.p2 after the bounce
    \endverbatim

SourceFiles
    cohesiveHardSphereLaw.C

See also
    Foam::cohesionModel
    Foam::cohesiveHardSphereWallLaw
    Foam::CohesiveHardSphere
    src/core/collisionLaw/model.md
    doc/law.md
    doc/dictionary.md

\*---------------------------------------------------------------------------*/

#ifndef cohesiveHardSphereLaw_H
#define cohesiveHardSphereLaw_H

#include "cohesionModel.H"
#include "Enum.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class cohesiveHardSphereLaw Declaration
\*---------------------------------------------------------------------------*/

class cohesiveHardSphereLaw
{
public:

    // Public data types

        //- Whether Eq. 21 takes part in the agglomeration decision
        enum class tangentialCriterionType { paper, none };

        //- Inertia by which the agglomerate's spin is found
        enum class agglomerateInertiaType { paper, tensor };

        //- The state of one sphere
        struct sphere
        {
            //- Mass [kg]
            scalar m;

            //- Radius [m]
            scalar r;

            //- Centre [m]
            vector x;

            //- Velocity [m/s]
            vector U;

            //- Angular velocity [rad/s]
            vector omega;

            //- Moment of inertia of a solid sphere, (2/5) m r^2
            scalar I() const
            {
                return 0.4*m*r*r;
            }
        };

        //- The impulses on particle 1 and the cohesion law's contact
        //  duration: of one exchange, or summed over a collision's
        struct impulses
        {
            //- Repulsive normal impulse, Jn,a <= 0 [N s]
            scalar Jna = 0;

            //- Cohesive normal impulse, Jn,c >= 0 [N s]
            scalar Jnc = 0;

            //- Tangential impulse along t, Jt <= 0 [N s]
            scalar Jt = 0;

            //- Contact duration of the cohesion law [s]
            scalar tc = 0;

            //- Add those of another exchange
            void add(const impulses& other)
            {
                Jna += other.Jna;
                Jnc += other.Jnc;
                Jt += other.Jt;
                tc += other.tc;
            }
        };

        //- One impulse exchange between two spheres in contact
        struct exchange
        :
            impulses
        {
            //- Unit slip direction (zero without slip)
            vector t;

            //- Sliding throughout (case 1) rather than sticking (case 2)
            bool sliding;

            //- Eq. 20 holds: the cohesive impulse cancels the rebound
            bool normalCaptured;

            //- Eq. 21 holds: friction stops the relative translation
            bool tangentialCaptured;
        };

        //- A collision's exchanges, repeats included: the impulses and
        //  contact times summed
        struct summedExchanges
        :
            impulses
        {
            //- Regime of the first exchange
            bool sliding = false;

            //- Eq. 20 held in the first exchange: the pair came below its
            //  critical sticking speed
            bool belowCritical = false;

            //- Immediate re-collisions (paper reading of Eq. 21)
            label repeats = 0;
        };

        //- The result of one collision
        struct outcome
        :
            summedExchanges
        {
            //- The pair formed an agglomerate
            bool agglomerated = false;

            //- The pair after a bounce
            sphere p1;
            sphere p2;

            //- The agglomerate
            sphere agglomerate;
        };

        //- The result of a collision with an immovable body (a wall, a
        //  deposit: infinite mass, at rest)
        struct immovableOutcome
        :
            summedExchanges
        {
            //- The body captured the sphere (Eqs. 20, 21)
            bool captured = false;

            //- The sphere after the collision
            sphere p;
        };


    // Static data

        //- Names of tangentialCriterionType
        static const Enum<tangentialCriterionType> tangentialCriterionNames;

        //- Names of agglomerateInertiaType
        static const Enum<agglomerateInertiaType> agglomerateInertiaNames;

        //- Cap on the immediate re-collisions of one collision
        static const label maxRepeats = 100;


private:

    // Private data

        //- Normal restitution coefficient [-]
        scalar e_;

        //- Dynamic friction coefficient [-]
        scalar f_;

        //- Eq. 21 in or out of the agglomeration decision
        tangentialCriterionType tangentialCriterion_;

        //- Inertia of the agglomerate
        agglomerateInertiaType agglomerateInertia_;

        //- Whether captured pairs agglomerate
        bool agglomeration_;

        //- The cohesion law giving Jn,c
        autoPtr<cohesionModel> cohesion_;


public:

    // Constructors

        //- Construct from the cohesiveHardSphereCoeffs dictionary
        explicit cohesiveHardSphereLaw(const dictionary& coeffs);


    // Member Functions

        // Access

            scalar e() const
            {
                return e_;
            }

            scalar f() const
            {
                return f_;
            }

            tangentialCriterionType tangentialCriterion() const
            {
                return tangentialCriterion_;
            }

            agglomerateInertiaType agglomerateInertia() const
            {
                return agglomerateInertia_;
            }

            bool agglomeration() const
            {
                return agglomeration_;
            }

            const cohesionModel& cohesion() const
            {
                return *cohesion_;
            }


        // The law

            //- Effective mass m* = m1 m2/(m1 + m2)
            static scalar mEff(const sphere& p1, const sphere& p2);

            //- Effective radius r* = r1 r2/(r1 + r2)
            static scalar rEff(const sphere& p1, const sphere& p2);

            //- Unit normal from particle 1 to particle 2
            static vector normal(const sphere& p1, const sphere& p2);

            //- Slip velocity of the contact point, Gct0 (Eq. 10)
            static vector Gct(const sphere& p1, const sphere& p2, const vector& n);

            //- One impulse exchange of a contact of effective mass mEff and
            //  radius rEff approaching along n at the relative velocity G0
            //  with the contact point's slip Gct0, for restitution e,
            //  friction f and a cohesion law: of a pair, or of a sphere
            //  and a wall (cohesiveHardSphereWallLaw)
            static exchange impulse
            (
                const scalar mEff,
                const scalar rEff,
                const vector& n,
                const vector& G0,
                const vector& Gct0,
                const scalar e,
                const scalar f,
                const cohesionModel& cohesion
            );

            //- Whether the exchange captures (Eq. 20, and Eq. 21 when
            //  sliding under tangentialCriterion paper)
            static bool captures
            (
                const exchange& ex,
                const tangentialCriterionType tangentialCriterion
            );

            //- One impulse exchange of a pair approaching along n
            exchange impulse
            (
                const sphere& p1,
                const sphere& p2,
                const vector& n
            ) const;

            //- Whether the exchange forms an agglomerate (Eqs. 20, 21)
            bool agglomerates(const exchange& ex) const;

            //- Apply the exchange to both spheres (Eq. 6)
            static void apply
            (
                const exchange& ex,
                const vector& n,
                sphere& p1,
                sphere& p2
            );

            //- The agglomerate of a pair in contact (Eqs. 22-27)
            sphere agglomerate(const sphere& p1, const sphere& p2) const;

            //- The whole collision of an approaching pair in contact
            outcome collide(const sphere& p1, const sphere& p2) const;

            //- The exchanges of sphere p with an immovable body it meets
            //  along n (m* = m; rEff: r of a wall, r* of a deposit) until
            //  it bounces or the body captures it
            static immovableOutcome collideImmovable
            (
                const sphere& p,
                const vector& n,
                const scalar rEff,
                const scalar e,
                const scalar f,
                const cohesionModel& cohesion,
                const tangentialCriterionType tangentialCriterion
            );

            //- The collision of sphere p1 with the immovable sphere p2 (a
            //  deposit), by this law's coefficients
            immovableOutcome collideFixed
            (
                const sphere& p1,
                const sphere& p2
            ) const;

            //- Normal approach speed below which Eq. 20 captures a pair of
            //  effective mass mEff and radius rEff [m/s] (0 without
            //  cohesion; Jn,c/n.G0 falls with n.G0 for every law)
            scalar criticalSpeed(const scalar mEff, const scalar rEff) const;

            //- The same for restitution e and a cohesion law (of a pair,
            //  or of a sphere and a wall)
            static scalar criticalSpeed
            (
                const cohesionModel& cohesion,
                const scalar e,
                const scalar mEff,
                const scalar rEff
            );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
