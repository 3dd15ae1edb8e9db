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
    noLoss_(false),
    vCrit_(0),
    dq_(0),
    eEff_(),
    slope_(),
    errorBound_(0),
    reported_(),
    lastREff_(-1)
{
    using namespace coeffReaders;
    const dictionary& dict = coeffDict();

    checkKeys(dict, {"A", "E", "nu", "Dc", "attractionTail"});

    A_ = getScalar(dict, "A", hamakerRange());
    const scalar E = getScalar(dict, "E", youngsModulusRange());
    const scalar nu = getScalar(dict, "nu", open(-1, 0.5));
    EEff_ = contactModulus(E, nu, particleMaterial);
    Dc_ = getScalarOrDefault(dict, "Dc", 2e-10, contactSeparationRange());
    attractionTail_ = getSwitchOrDefault(dict, "attractionTail", false);

    // No finite damping gives e = 0
    e_ = getScalar(coeffs, "e", range{0, false, 1, true, false});
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::tabulatedContact::eEffInterpolated
(
    const scalar v
) const
{
    const scalar t = std::sqrt(std::log(v/vCrit_))/dq_;

    if (t >= nIntervals)
    {
        // The deficit falls as v^(-6/5) beyond the table (adhesion against
        // the largest Hertz force), continued from the table's last speed
        // (3.5e-6 there for e = 0.9)
        return
            e_
          - (e_ - eEff_[nIntervals])*std::pow(tableSpan*vCrit_/v, 1.2);
    }

    // Monotone cubic Hermite in q on the interval k, so that it never
    // leaves [0, e_eff(1e4 vc)] < e
    const label k = label(t);
    const scalar s = t - k;
    const scalar s2 = s*s;
    const scalar s3 = s2*s;
    return
        (2*s3 - 3*s2 + 1)*eEff_[k]
      + (s3 - 2*s2 + s)*dq_*slope_[k]
      + (3*s2 - 2*s3)*eEff_[k + 1]
      + (s3 - s2)*dq_*slope_[k + 1];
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



Foam::scalar Foam::tabulatedContact::departureSpeed
(
    const scalar mEff,
    const scalar rEff,
    const scalar u
) const
{
    // The tail's well: its depth over m*, 2 W/m* [m^2/s^2]
    const scalar well =
        attractionTail_ ? 2*A_*rEff/(6*Dc_)/mEff : scalar(0);
    const scalar uc = well > 0 ? std::sqrt(sqr(u) + well) : u;
    const scalar v = uc/speedUnit(mEff, rEff);
    if (v <= vCrit_)
    {
        return 0;
    }
    const scalar away = sqr(eEffInterpolated(v)*uc) - well;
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
            << ": every pair departs at e times its approach, Jn,c = 0"
            << endl;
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

    auto direct = [&](const scalar v)
    {
        return departure(v, 0)/v;
    };

    dq_ = std::sqrt(std::log(tableSpan))/nIntervals;
    eEff_.setSize(nIntervals + 1);
    slope_.setSize(nIntervals + 1);

    eEff_[0] = 0;
    for (label i = 1; i <= nIntervals; ++i)
    {
        eEff_[i] = direct(vCrit_*std::exp(sqr(i*dq_)));
    }

    // Fritsch-Butland slopes: a monotone interpolant of the monotone data
    scalarList d(nIntervals);
    forAll(d, i)
    {
        d[i] = (eEff_[i + 1] - eEff_[i])/dq_;
    }
    for (label i = 1; i < nIntervals; ++i)
    {
        slope_[i] =
            d[i - 1]*d[i] > 0 ? 2*d[i - 1]*d[i]/(d[i - 1] + d[i]) : 0;
    }

    // e_eff is odd in q (its square is smooth in q^2): the slope at zero of
    // the odd cubic through the first two nodes
    slope_[0] = min(max((8*eEff_[1] - eEff_[2])/(6*dq_), 0.0), 3*d[0]);

    // The tail's slope, so that the interpolant continues smoothly into it
    const scalar qEnd = nIntervals*dq_;
    slope_[nIntervals] =
        min(max(2.4*(e_ - eEff_[nIntervals])*qEnd, 0.0), 3*d[nIntervals - 1]);

    // The error against direct integration at the table's midpoints (and
    // beyond it), which the log gives
    errorBound_ = 0;
    for (label i = 0; i < nIntervals; ++i)
    {
        const scalar v = vCrit_*std::exp(sqr((i + 0.5)*dq_));
        errorBound_ = max(errorBound_, mag(eEffInterpolated(v) - direct(v)));
    }
    for (const scalar beyond : {10.0, 100.0})
    {
        const scalar v = beyond*tableSpan*vCrit_;
        errorBound_ = max(errorBound_, mag(eEffInterpolated(v) - direct(v)));
    }

    Info<< type() << ": alpha = " << alpha_
        << " (eta = alpha sqrt(m* k_n), " << stiffness << ") for the"
        << " dry restitution e = " << e_
        << "; critical reduced approach speed " << vCrit_
        << "; table of " << nIntervals + 1 << " speeds to " << tableSpan
        << " times it, interpolation error " << errorBound_
        << " (largest at its midpoints)" << endl;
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
        return impulse{0, 0};
    }

    if (attractionTail_)
    {
        const scalar away = departureSpeed(mEff, rEff, nG0);
        // Sticks (Jn = 0, and Eq. 20 holds by m* n.G0), or departs at the
        // speed away from the well
        return impulse{mEff*(away > 0 ? e_*nG0 - away : (1 + e_)*nG0), 0};
    }

    const scalar v = nG0/speedUnit(mEff, rEff);

    if (v <= vCrit_)
    {
        // Sticks: Jn = 0, and Eq. 20 holds by m* n.G0
        return impulse{mEff*(1 + e_)*nG0, 0};
    }

    // Departs at e_eff n.G0, as resolved
    return impulse{mEff*(e_ - eEffInterpolated(v))*nG0, 0};
}


// ************************************************************************* //
