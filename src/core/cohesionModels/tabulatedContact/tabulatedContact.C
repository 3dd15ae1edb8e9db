/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "tabulatedContact.H"
#include "reducedContact.H"
#include "reducedForces.H"
#include "coeffReaders.H"
#include "Pstream.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::scalar Foam::tabulatedContact::tableSpan = 1e4;

const Foam::Enum<Foam::tabulatedContact::frictionLoadType>
Foam::tabulatedContact::frictionLoadTypeNames
({
    {frictionLoadType::resolved, "resolved"},
    {frictionLoadType::hardSphere, "hardSphere"},
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::scalar;

//- Tsuji's alpha whose dry restitution (any speed) is e in (0, 1), by
//  bisection: restitution falls as alpha grows
scalar dampingFor(const scalar e)
{
    auto restitutes = [e](const scalar alpha)
    {
        // Given up once below e: only the comparison counts
        const Foam::hertzForce dry(0, alpha);
        return Foam::reducedContact<Foam::hertzForce>(dry).departure(1, e) > e;
    };

    scalar lo = 0, hi = 1;
    while (restitutes(hi))
    {
        lo = hi;
        hi *= 2;
    }
    while (hi - lo > 1e-13*hi)
    {
        const scalar mid = 0.5*(lo + hi);
        (restitutes(mid) ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}


//- Reduced approach speed below which a contact (departure speed of the
//  approach speed) sticks, by bisection in log v
template<class Departure>
scalar stickingSpeed(const Departure& departure)
{
    auto sticks = [&departure](const scalar v)
    {
        return departure(v) == 0;
    };

    scalar lo = 1, hi = 1;
    while (!sticks(lo))
    {
        lo /= 2;
    }
    while (sticks(hi))
    {
        hi *= 2;
    }
    while (hi/lo - 1 > 1e-12)
    {
        const scalar mid = std::sqrt(lo*hi);
        (sticks(mid) ? lo : hi) = mid;
    }
    return std::sqrt(lo*hi);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::tabulatedContact::tabulatedContact
(
    const dictionary& coeffs,
    const dictionary* particleMaterial,
    const word& type
)
:
    cohesionModel(coeffs, type),
    A_(0),
    EEff_(0),
    Dc_(0),
    e_(0),
    alpha_(0),
    attractionTail_(false),
    frictionLoad_(frictionLoadType::resolved),
    noLoss_(false),
    vCrit_(0),
    dq_(0),
    eEff_(),
    slope_(),
    errorBound_(0),
    duration_(),
    durationSlope_(),
    durationErrorBound_(0),
    reported_(),
    lastREff_(-1)
{
    using namespace coeffReaders;
    const dictionary& dict = coeffDict();

    checkKeys(dict, {"A", "E", "nu", "Dc", "attractionTail", "frictionLoad"});

    const hamakerCoeffs h(readHamaker(particleMaterial));
    A_ = h.A;
    EEff_ = h.EEff;
    Dc_ = h.Dc;
    attractionTail_ = getSwitchOrDefault(dict, "attractionTail", false);
    frictionLoad_ = getChoiceOrDefault
    (
        dict,
        "frictionLoad",
        frictionLoadTypeNames,
        frictionLoadType::resolved
    );

    // No finite damping gives e = 0
    e_ = getScalar(coeffs, "e", range{0, false, 1, true, false});
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::tabulatedContact::interpolate
(
    const scalarList& y,
    const scalarList& dy,
    const scalar t
) const
{
    const label k = label(t);
    const scalar s = t - k;
    const scalar s2 = s*s;
    const scalar s3 = s2*s;
    return
        (2*s3 - 3*s2 + 1)*y[k]
      + (s3 - 2*s2 + s)*dq_*dy[k]
      + (3*s2 - 2*s3)*y[k + 1]
      + (s3 - s2)*dq_*dy[k + 1];
}


void Foam::tabulatedContact::innerSlopes
(
    const scalarList& y,
    scalarList& dy
) const
{
    dy.setSize(y.size());
    for (label i = 1; i < nIntervals; ++i)
    {
        const scalar before = (y[i] - y[i - 1])/dq_;
        const scalar after = (y[i + 1] - y[i])/dq_;
        dy[i] = before*after > 0 ? 2*before*after/(before + after) : 0;
    }
}


Foam::tabulatedContact::contact Foam::tabulatedContact::contactAt
(
    const scalar v
) const
{
    contact c;
    c.v = v;
    c.t = std::sqrt(std::log(v/vCrit_))/dq_;
    c.eEff = eEffInterpolated(c);
    return c;
}


Foam::scalar Foam::tabulatedContact::eEffInterpolated
(
    const contact& c
) const
{
    const scalar v = c.v;
    const scalar t = c.t;

    if (t >= nIntervals)
    {
        // The deficit falls as v^(-6/5) beyond the table (adhesion against
        // the largest Hertz force), continued from the table's last speed
        // (3.5e-6 there for e = 0.9)
        return
            e_
          - (e_ - eEff_[nIntervals])*std::pow(tableSpan*vCrit_/v, 1.2);
    }

    // Monotone in q on the interval, so that it never leaves
    // [0, e_eff(1e4 vc)] < e
    return interpolate(eEff_, slope_, t);
}


Foam::scalar Foam::tabulatedContact::durationInterpolated
(
    const contact& c
) const
{
    if (c.t >= nIntervals)
    {
        // Hertz's duration with Tsuji's damping, v^(-1/5), the pull's
        // share falling as v^(-6/5)
        return duration_[nIntervals]*std::pow(tableSpan*vCrit_/c.v, 0.2);
    }

    return interpolate(duration_, durationSlope_, c.t);
}


Foam::scalar Foam::tabulatedContact::resolvedLoad
(
    const scalar mEff,
    const scalar V,
    const contact& c
) const
{
    // Net impulse (1 + e_eff) v less the damping's, plus twice the
    // pull-off (the unit force) over the duration
    return
        mEff*V
       *((1 + c.eEff)*c.v - dampingImpulse() + 2*durationInterpolated(c));
}


void Foam::tabulatedContact::report
(
    const scalar mEff,
    const scalar rEff
) const
{
    lastREff_ = rEff;

    // Effective radii within 1e-6 of each other are one pair type
    const label key = label(std::lround(std::log(rEff)*1e6));
    if (!reported_.insert(key))
    {
        return;
    }

    const scalar mu = taborParameter(rEff);
    OStringStream msg;
    msg << type() << ": pair type r* = " << rEff << " m: Tabor parameter mu = "
        << mu;
    if (!noLoss_)
    {
        msg << ", critical normal approach speed "
            << criticalSpeed(mEff, rEff) << " m/s (m* = " << mEff
            << " kg" << (attractionTail_ ? ", with the attraction tail" : "")
            << ")";
    }

    const bool outside = outsideTaborRange(mu, msg);
    if (outside)
    {
        WarningInFunction << msg.str().c_str() << endl;
    }
    else
    {
        Info<< msg.str().c_str() << endl;
    }

    // The others' logs stay silent on Info and warnings: each processor
    // reports the types it meets
    if (Pstream::parRun() && !Pstream::master())
    {
        Pout<< (outside ? "Warning: " : "") << msg.str().c_str() << endl;
    }
}



Foam::scalar Foam::tabulatedContact::wellSpeed2
(
    const scalar mEff,
    const scalar rEff
) const
{
    return attractionTail_ ? 2*A_*rEff/(6*Dc_)/mEff : scalar(0);
}


Foam::scalar Foam::tabulatedContact::departureSpeed
(
    const scalar mEff,
    const scalar rEff,
    const scalar u,
    contact* at
) const
{
    const scalar well = wellSpeed2(mEff, rEff);
    const scalar uc = well > 0 ? std::sqrt(sqr(u) + well) : u;
    const scalar v = uc/speedUnit(mEff, rEff);
    if (v <= vCrit_)
    {
        return 0;
    }
    const contact c(contactAt(v));
    if (at)
    {
        *at = c;
    }
    const scalar away = sqr(c.eEff*uc) - well;
    return away > 0 ? std::sqrt(away) : scalar(0);
}


Foam::scalar Foam::tabulatedContact::criticalSpeed
(
    const scalar mEff,
    const scalar rEff
) const
{
    const scalar uCrit = vCrit_*speedUnit(mEff, rEff);
    if (!attractionTail_)
    {
        return uCrit;
    }
    // Sticking ends at one speed, above the contact's own critical speed
    scalar lo = 0, hi = uCrit;
    while (departureSpeed(mEff, rEff, hi) == 0)
    {
        lo = hi;
        hi *= 2;
    }
    while (hi - lo > 1e-12*hi)
    {
        const scalar mid = 0.5*(lo + hi);
        (departureSpeed(mEff, rEff, mid) == 0 ? lo : hi) = mid;
    }
    return hi;
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::tabulatedContact::tabulate
(
    const bool noLoss,
    const char* why,
    const char* stiffness
)
{
    noLoss_ = noLoss;
    if (noLoss_)
    {
        Info<< type() << ": " << why
            << ": every pair departs at e times its approach, Jn,c = 0";
        // Without adhesion the hard sphere's load is the resolved one
        if (frictionLoad_ == frictionLoadType::resolved && A_ > 0)
        {
            Info<< "; frictionLoad resolved has no table here: the friction"
                << " acts on the hard sphere's load, |Jn,a| + Jn,c";
        }
        Info<< endl;
        return;
    }

    // alpha from e and the critical reduced approach speed vc by
    // bisection, the effective restitution e_eff(v) on 129 speeds from vc
    // to 1e4 vc, evenly in q = sqrt(ln(v/vc)), where e_eff rises linearly
    // from zero; all by adaptive Dormand-Prince 5(4) integration of the
    // reduced contact
    alpha_ = e_ < 1 ? tsujiAlpha(e_) : 0;
    vCrit_ = stickingSpeed
    (
        [this](const scalar v)
        {
            return departure(v, 0);
        }
    );

    // The effective restitution and the duration of a departing contact
    auto direct = [&](const scalar v, scalar& duration)
    {
        return departure(v, 0, &duration)/v;
    };

    dq_ = std::sqrt(std::log(tableSpan))/nIntervals;
    eEff_.setSize(nIntervals + 1);
    duration_.setSize(nIntervals + 1);

    eEff_[0] = 0;
    for (label i = 1; i <= nIntervals; ++i)
    {
        eEff_[i] = direct(vCrit_*std::exp(sqr(i*dq_)), duration_[i]);
    }

    // The duration is finite at vc (the pair leaves against a finite pull)
    // and smooth in q: quadratic extrapolation to the critical node, where
    // the contact itself would not end
    duration_[0] = 3*duration_[1] - 3*duration_[2] + duration_[3];

    innerSlopes(eEff_, slope_);
    innerSlopes(duration_, durationSlope_);

    // e_eff is odd in q (its square is smooth in q^2): the slope at zero of
    // the odd cubic through the first two nodes
    const scalar first = (eEff_[1] - eEff_[0])/dq_;
    slope_[0] = min(max((8*eEff_[1] - eEff_[2])/(6*dq_), 0.0), 3*first);
    durationSlope_[0] =
        (-3*duration_[0] + 4*duration_[1] - duration_[2])/(2*dq_);

    // The tails' slopes, so that the interpolants continue smoothly into
    // them: d/dq of v^(-6/5) and v^(-1/5) with v = vc exp(q^2)
    const scalar qEnd = nIntervals*dq_;
    const scalar last = (eEff_[nIntervals] - eEff_[nIntervals - 1])/dq_;
    slope_[nIntervals] =
        min(max(2.4*(e_ - eEff_[nIntervals])*qEnd, 0.0), 3*last);
    durationSlope_[nIntervals] = -0.4*qEnd*duration_[nIntervals];

    // The errors against direct integration at the table's midpoints (and
    // beyond it), which the log gives
    errorBound_ = 0;
    durationErrorBound_ = 0;
    auto measure = [&](const scalar v)
    {
        scalar duration = 0;
        const scalar eEff = direct(v, duration);
        const contact c(contactAt(v));
        errorBound_ = max(errorBound_, mag(c.eEff - eEff));
        durationErrorBound_ = max
        (
            durationErrorBound_,
            mag(durationInterpolated(c)/duration - 1)
        );
    };
    for (label i = 0; i < nIntervals; ++i)
    {
        measure(vCrit_*std::exp(sqr((i + 0.5)*dq_)));
    }
    for (const scalar beyond : {10.0, 100.0})
    {
        measure(beyond*tableSpan*vCrit_);
    }

    Info<< type() << ": alpha = " << alpha_
        << " (eta = alpha sqrt(m* k_n), " << stiffness << ") for the"
        << " dry restitution e = " << e_
        << "; critical reduced approach speed " << vCrit_
        << "; table of " << nIntervals + 1 << " speeds to " << tableSpan
        << " times it, interpolation error " << errorBound_
        << " (largest at its midpoints); contact duration at vc "
        << duration_[0] << ", relative error " << durationErrorBound_
        << "; friction on the "
        << (
               frictionLoad_ == frictionLoadType::resolved
             ? "resolved contact's load, m* (1 + e_eff) u + 2 F t_c - J_d"
             : "hard sphere's load, |Jn,a| + Jn,c"
           )
        << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::tabulatedContact::tsujiAlpha(const scalar e)
{
    return dampingFor(e);
}


Foam::scalar Foam::tabulatedContact::taborParameter
(
    const scalar rEff
) const
{
    return hamakerTabor(A_, Dc_, EEff_, rEff);
}


Foam::cohesionModel::impulse Foam::tabulatedContact::Jnc
(
    const scalar mEff,
    const scalar rEff,
    const scalar nG0
) const
{
    if (rEff != lastREff_)
    {
        report(mEff, rEff);
    }

    if (noLoss_)
    {
        return impulse{0, 0, hardSphereLoad};
    }

    const bool resolved = frictionLoad_ == frictionLoadType::resolved;

    // A pair that stays in contact bears the friction without end
    const scalar stuck = resolved ? VGREAT : hardSphereLoad;

    const scalar V = speedUnit(mEff, rEff);

    if (attractionTail_)
    {
        // The contact, at the speed the well gave
        contact c;
        const scalar away = departureSpeed(mEff, rEff, nG0, &c);
        if (away == 0)
        {
            // Sticks: Jn = 0, and Eq. 20 holds by m* n.G0
            return impulse{mEff*(1 + e_)*nG0, 0, stuck};
        }
        // Departs at the speed away from the well
        return impulse
        {
            mEff*(e_*nG0 - away),
            0,
            resolved ? resolvedLoad(mEff, V, c) : hardSphereLoad
        };
    }

    const scalar v = nG0/V;

    if (v <= vCrit_)
    {
        // Sticks: Jn = 0, and Eq. 20 holds by m* n.G0
        return impulse{mEff*(1 + e_)*nG0, 0, stuck};
    }

    // Departs at e_eff n.G0, as resolved
    const contact c(contactAt(v));
    return impulse
    {
        mEff*(e_ - c.eEff)*nG0,
        0,
        resolved ? resolvedLoad(mEff, V, c) : hardSphereLoad
    };
}


// ************************************************************************* //
