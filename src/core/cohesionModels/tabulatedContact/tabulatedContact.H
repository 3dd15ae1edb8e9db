/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::tabulatedContact

Description
    The base of the cohesion laws that give the hard sphere the normal
    outcome of a resolved head-on adhesive contact with Tsuji's damping
    (hertzDMT, hertzJKR): the coefficients they share, the table of the
    effective restitution in the contact's own units, and the impulse.

    In the contact's units (a law's speedUnit V of a pair) the reduced
    contact depends on Tsuji's alpha alone, which the model's e gives. So
    once, at construction, the critical reduced approach speed vc below
    which the pair never separates is found by bisection and the effective
    restitution e_eff(v) = departure speed/approach speed tabulated on 129
    speeds from vc to 1e4 vc, evenly in q = sqrt(ln(v/vc)), where e_eff
    rises linearly from zero; a monotone cubic interpolates it, and beyond
    the table the deficit e - e_eff falls as v^(-6/5) (the adhesion's work
    against the damped Hertz overlap). The log gives the interpolation
    error measured against direct integration.

    Head-on approach speed u = n.G0, v = u/V:
    - v > vc, the resolved contact separates: Jn,c = m* (e - e_eff) u, so
      that the law's departure normal speed e u - Jn,c/m* is e_eff u;
    - v <= vc, it sticks: Jn,c = m* (1 + e) u, which cancels Jn,a and
      passes Eq. 20 by m* u.
    With attractionTail on, the pair also attracts outside contact, by the
    Hamaker force A r* / (6 D^2) of Eq. 28 for separations D > Dc (equal to
    the adhesion 2 pi w r* at contact, w = A/(12 pi Dc^2)): a conservative
    well of depth W = A r* / (6 Dc), which speeds the approach to
    u_c = sqrt(u^2 + 2 W/m*) at contact and slows the departure from
    e_eff(u_c) u_c at contact to sqrt((e_eff u_c)^2 - 2 W/m*) away, or
    holds it where that is not positive.
    The friction's load (frictionLoad resolved, the default) is the
    resolved contact's: Coulomb's slider of the soft sphere (pairModel
    hertzDMT, LAMMPS' granular) bears the repulsion plus the pull-off
    force F, |F_ne + 2 F|, so over the contact of duration t_c it bears
    m* (1 + e_eff) u + 2 F t_c - J_d (J_d the damping's net impulse, 0 for
    DMT; the attraction tail acts apart, and bears none), and the
    tangential impulse is at most f times that. t_c is tabulated beside
    e_eff (in the contact's time unit, beyond the table as Hertz's
    v^(-1/5)); a pair that sticks bears without end, and slides never.
    frictionLoad hardSphere keeps the law's earlier load, Eq. 7's with
    the cohesive impulse, |Jn,a| + Jn,c = m* (1 + 2e - e_eff) u, 2-3 times
    smaller near the critical speed. A contact without a table (DMT at
    e = 1) bears the hard sphere's load, and the log says so.
    tc = 0: the impulse is not a force over a time. Each pair type
    (effective radius) logs its Tabor parameter when it first collides,
    with a warning outside the law's range of it.

SourceFiles
    tabulatedContact.C

See also
    Foam::reducedContact
    Foam::cohesionModels::hertzDMT
    Foam::cohesionModels::hertzJKR
    doc/cohesion.md

\*---------------------------------------------------------------------------*/

#ifndef tabulatedContact_H
#define tabulatedContact_H

#include "cohesionModel.H"
#include "scalarList.H"
#include "HashSet.H"
#include "OStringStream.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class tabulatedContact Declaration
\*---------------------------------------------------------------------------*/

class tabulatedContact
:
    public cohesionModel
{
public:

    //- The load the friction acts against
    enum class frictionLoadType { resolved, hardSphere };

    //- Names of frictionLoadType
    static const Enum<frictionLoadType> frictionLoadTypeNames;


    // Static data

        //- Intervals of the table
        static const label nIntervals = 128;

        //- Largest approach speed of the table over the critical one
        static const scalar tableSpan;


private:

    // Private data

        //- Hamaker constant [J]
        scalar A_;

        //- Effective Young's modulus of the contact [Pa]
        scalar EEff_;

        //- Surface separation at contact [m]
        scalar Dc_;

        //- The model's normal restitution [-]
        scalar e_;

        //- Tsuji's damping coefficient whose dry restitution is e [-]
        scalar alpha_;

        //- The Hamaker attraction outside contact (off: none)
        bool attractionTail_;

        //- The load the friction acts against
        frictionLoadType frictionLoad_;

        //- Every pair departs at e times its approach (A = 0, or a law
        //  without hysteresis at e = 1)
        bool noLoss_;

        //- Critical reduced approach speed [-]
        scalar vCrit_;

        //- Table step in q = sqrt(ln(v/vCrit))
        scalar dq_;

        //- Effective restitution at the table's speeds
        scalarList eEff_;

        //- Its derivative in q there
        scalarList slope_;

        //- Largest interpolation error measured at construction [-]
        scalar errorBound_;

        //- Reduced contact duration at the table's speeds, and its
        //  derivative in q there (empty without a resolved load)
        scalarList duration_;
        scalarList durationSlope_;

        //- Largest relative interpolation error of the duration [-]
        scalar durationErrorBound_;

        //- Quantised log(r*) of the pair types reported so far
        mutable labelHashSet reported_;

        //- r* of the last collision, reported [m]
        mutable scalar lastREff_;


    // Private Member Functions

        //- Monotone cubic Hermite interpolation of the nodes y of slopes
        //  dy at t intervals from the first (t < nIntervals)
        scalar interpolate
        (
            const scalarList& y,
            const scalarList& dy,
            const scalar t
        ) const;

        //- Fritsch-Butland slopes of the nodes y at the inner nodes: a
        //  monotone interpolant of monotone data; the end slopes are left
        void innerSlopes(const scalarList& y, scalarList& dy) const;

        //- A contact that departs: its reduced approach speed v > vCrit,
        //  its place t in the table (intervals from vCrit, in q), and its
        //  effective restitution there
        struct contact
        {
            scalar v;
            scalar t;
            scalar eEff;
        };

        //- The contact at reduced approach speed v > vCrit: its place in
        //  the table found once, for its e_eff and its duration
        contact contactAt(const scalar v) const;

        //- Effective restitution of the contact, interpolated (its eEff
        //  need not be set)
        scalar eEffInterpolated(const contact& c) const;

        //- Reduced duration of the contact, interpolated
        scalar durationInterpolated(const contact& c) const;

        //- The friction's load of the contact: m* V times the reduced load
        scalar resolvedLoad
        (
            const scalar mEff,
            const scalar V,
            const contact& c
        ) const;

        //- Log the Tabor parameter of a new pair type, once
        void report(const scalar mEff, const scalar rEff) const;

        //- The tail's well: its depth W over m*, twice (0 without the
        //  tail) [m^2/s^2]
        scalar wellSpeed2(const scalar mEff, const scalar rEff) const;

        //- The normal departure speed of a pair approaching at u (0 where
        //  it sticks) [m/s]; at: where it departs from contact, the
        //  contact
        scalar departureSpeed
        (
            const scalar mEff,
            const scalar rEff,
            const scalar u,
            contact* at = nullptr
        ) const;

        //- The largest normal approach speed at which a pair sticks [m/s]
        scalar criticalSpeed(const scalar mEff, const scalar rEff) const;


protected:

    // Protected Member Functions

        //- The law's departure speed at reduced approach speed v, 0 once
        //  below floor, and with duration its reduced time in contact
        //  (reducedContact::departure)
        virtual scalar departure
        (
            const scalar v,
            const scalar floor,
            scalar* duration = nullptr
        ) const = 0;

        //- The damping's reduced net impulse over a whole contact
        //  (dampingImpulse of reducedForces.H)
        virtual scalar dampingImpulse() const = 0;

        //- Whether mu is outside the law's range of the Tabor parameter,
        //  and if so what to say of it
        virtual bool outsideTaborRange(const scalar mu, OStringStream& msg)
            const = 0;

        //- Tabulate, and log what was found (stiffness: the k_n of the
        //  law's damping); noLoss: every pair departs at e times its
        //  approach, Jn,c = 0 (why: what the log says)
        void tabulate
        (
            const bool noLoss,
            const char* why,
            const char* stiffness
        );


public:

    // Constructors

        //- Read A, E, nu, Dc, attractionTail, frictionLoad of <type>Coeffs
        //  and e of coeffs
        tabulatedContact
        (
            const dictionary& coeffs,
            const dictionary* particleMaterial,
            const word& type
        );


    //- Destructor
    virtual ~tabulatedContact() = default;


    // Member Functions

        //- Hamaker constant [J]
        scalar A() const
        {
            return A_;
        }

        //- Effective Young's modulus of the contact (of two particles, or
        //  of particle and wall) [Pa]
        scalar EEff() const
        {
            return EEff_;
        }

        //- Surface separation at contact [m]
        scalar Dc() const
        {
            return Dc_;
        }

        //- Whether the pair attracts outside contact
        bool attractionTail() const
        {
            return attractionTail_;
        }

        //- The load the friction acts against
        frictionLoadType frictionLoad() const
        {
            return frictionLoad_;
        }

        //- The model's normal restitution
        scalar e() const
        {
            return e_;
        }

        //- Tsuji's alpha of e
        scalar alpha() const
        {
            return alpha_;
        }

        //- Tsuji's alpha (eta = alpha sqrt(m* k_n), k_n the Hertz tangent
        //  stiffness 2 E* sqrt(r* delta)) whose dry head-on restitution is
        //  e in (0, 1), at any speed; the laws' own, for the soft-sphere
        //  pair model hertzDMT too
        static scalar tsujiAlpha(const scalar e);

        //- Speed unit V of a pair [m/s]
        virtual scalar speedUnit(const scalar mEff, const scalar rEff) const
            = 0;

        //- Tabor parameter of a pair (hamakerTabor) [-]
        virtual scalar taborParameter(const scalar rEff) const;

        //- Jn,c giving the resolved contact's departure, or capture
        virtual impulse Jnc
        (
            const scalar mEff,
            const scalar rEff,
            const scalar nG0
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
