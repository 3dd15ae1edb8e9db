/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hertzDMT.H"
#include "coeffReaders.H"
#include "mathematicalConstants.H"
#include "OStringStream.H"
#include "Pstream.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{
    defineTypeNameAndDebug(hertzDMT, 0);
    addToRunTimeSelectionTable(cohesionModel, hertzDMT, dictionary);
}
}

const Foam::scalar Foam::cohesionModels::hertzDMT::tableSpan = 1e4;



// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using Foam::scalar;
using Foam::label;

// Relative tolerance of a step, on the contact's overlap and speed
const scalar tolerance = 1e-10;

const label maxSteps = 100000;

//- The reduced head-on contact x'' = a - x^(3/2) - beta x^(1/4) x' while
//  x > 0: a = 1 with adhesion, 0 without; beta = alpha sqrt(3/2)
class reducedContact
{
    scalar a_;
    scalar beta_;

    scalar accel(const scalar x, const scalar u) const
    {
        // Stages of a step that ends past x = 0 see the pull alone
        if (x <= 0)
        {
            return a_;
        }
        const scalar r = std::sqrt(x);
        return a_ - x*r - beta_*std::sqrt(r)*u;
    }

    //- One Dormand-Prince 5(4) step of size h: the fifth-order state and
    //  the difference to the fourth order
    void step
    (
        const scalar x,
        const scalar u,
        const scalar h,
        scalar& x5,
        scalar& u5,
        scalar& errX,
        scalar& errU
    ) const
    {
        static constexpr scalar A[7][6] =
        {
            {0, 0, 0, 0, 0, 0},
            {1.0/5, 0, 0, 0, 0, 0},
            {3.0/40, 9.0/40, 0, 0, 0, 0},
            {44.0/45, -56.0/15, 32.0/9, 0, 0, 0},
            {19372.0/6561, -25360.0/2187, 64448.0/6561, -212.0/729, 0, 0},
            {9017.0/3168, -355.0/33, 46732.0/5247, 49.0/176, -5103.0/18656, 0},
            {35.0/384, 0, 500.0/1113, 125.0/192, -2187.0/6784, 11.0/84}
        };
        static constexpr scalar E[7] =
        {
            71.0/57600, 0, -71.0/16695, 71.0/1920, -17253.0/339200,
            22.0/525, -1.0/40
        };

        scalar kx[7], ku[7];
        for (int i = 0; i < 7; ++i)
        {
            scalar xi = x, ui = u;
            for (int j = 0; j < i; ++j)
            {
                xi += h*A[i][j]*kx[j];
                ui += h*A[i][j]*ku[j];
            }
            kx[i] = ui;
            ku[i] = accel(xi, ui);
        }

        // The last row of A holds the fifth-order weights
        x5 = x;
        u5 = u;
        errX = 0;
        errU = 0;
        for (int j = 0; j < 7; ++j)
        {
            if (j < 6)
            {
                x5 += h*A[6][j]*kx[j];
                u5 += h*A[6][j]*ku[j];
            }
            errX += h*E[j]*kx[j];
            errU += h*E[j]*ku[j];
        }
    }

    //- The speed at x = 0 of the step from (x, u) that crosses it within h
    scalar landingSpeed
    (
        const scalar x,
        const scalar u,
        const scalar h,
        const scalar xEnd,
        const scalar xScale
    ) const
    {
        // Newton on the step size, kept in the bracket [lo, hi]
        scalar lo = 0, hi = h, hh = h*x/(x - xEnd);
        scalar xe = 0, ue = u, ex, eu;
        for (label iter = 0; iter < 100; ++iter)
        {
            step(x, u, hh, xe, ue, ex, eu);
            if (std::abs(xe) <= 1e-15*xScale)
            {
                break;
            }
            (xe > 0 ? lo : hi) = hh;
            const scalar newton = ue < 0 ? hh - xe/ue : lo;
            hh = (lo < newton && newton < hi) ? newton : 0.5*(lo + hi);
        }
        return ue;
    }


public:

    reducedContact(const scalar a, const scalar alpha)
    :
        a_(a),
        beta_(alpha*std::sqrt(1.5))
    {}

    //- Departure speed of a contact that starts at approach speed v; 0 as
    //  soon as the energy shows that it will be below floor (floor 0: the
    //  pair is bound and sticks)
    scalar departure(const scalar v, const scalar floor = 0) const
    {
        const scalar uScale = Foam::max(v, scalar(1));
        const scalar xScale = std::pow(uScale, 0.8);

        scalar x = 0, u = v;

        // x^(1/4) is singular at first touch: start tiny, let it grow
        scalar h = 1e-10*xScale/uScale;

        for (label stepi = 0; stepi < maxSteps; )
        {
            // Moving out, at most half the way to x = 0 a step, so that the
            // step that lands there, where x^(1/4) is singular again, is tiny
            if (u < 0 && x > 1e-13*xScale)
            {
                h = Foam::min(h, 0.5*x/(-u));
            }

            scalar x5, u5, ex, eu;
            step(x, u, h, x5, u5, ex, eu);
            const scalar err = Foam::max
            (
                std::abs(ex)/(tolerance*xScale),
                std::abs(eu)/(tolerance*uScale)
            );

            if (err <= 1)
            {
                if (x5 <= 0)
                {
                    return -landingSpeed(x, u, h, x5, xScale);
                }
                x = x5;
                u = u5;
                ++stepi;

                // Twice the energy; damping only removes it
                const scalar energy2 =
                    u*u + 0.8*x*x*std::sqrt(x) - 2*a_*x;
                if (energy2 < floor*floor)
                {
                    return 0;
                }
            }

            // The usual controller, growth and shrinking bounded
            h *=
                err > 0
              ? Foam::min(5.0, Foam::max(0.2, 0.9*std::pow(err, -0.2)))
              : 5;
        }

        FatalErrorInFunction
            << "The resolved contact at reduced approach speed " << v
            << " did not end in " << maxSteps << " steps" << Foam::nl
            << Foam::exit(Foam::FatalError);
        return 0;
    }
};


//- Tsuji's alpha whose dry restitution (any speed) is e in (0, 1), by
//  bisection: restitution falls as alpha grows
scalar dampingFor(const scalar e)
{
    auto restitutes = [e](const scalar alpha)
    {
        // Given up once below e: only the comparison counts
        return reducedContact(0, alpha).departure(1, e) > e;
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


//- Reduced approach speed below which the contact sticks, by bisection in
//  log v
scalar stickingSpeed(const reducedContact& contact)
{
    auto sticks = [&contact](const scalar v)
    {
        return contact.departure(v) == 0;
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

Foam::cohesionModels::hertzDMT::hertzDMT
(
    const dictionary& coeffs,
    const dictionary* particleMaterial
)
:
    cohesionModel(coeffs, typeName),
    A_(0),
    EEff_(0),
    Dc_(0),
    e_(0),
    alpha_(0),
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

    checkKeys(dict, {"A", "E", "nu", "Dc"});

    A_ = getScalar(dict, "A", hamakerRange());
    const scalar E = getScalar(dict, "E", youngsModulusRange());
    const scalar nu = getScalar(dict, "nu", open(-1, 0.5));
    EEff_ = contactModulus(E, nu, particleMaterial);
    Dc_ = getScalarOrDefault(dict, "Dc", 2e-10, contactSeparationRange());

    // No finite damping gives e = 0
    e_ = getScalar(coeffs, "e", range{0, false, 1, true, false});

    noLoss_ = A_ == 0 || e_ == 1;
    if (noLoss_)
    {
        Info<< "hertzDMT: "
            << (A_ == 0 ? "no adhesion (A = 0)" : "no damping (e = 1)")
            << ": every pair departs at e times its approach, Jn,c = 0"
            << endl;
        return;
    }

    tabulate();

    Info<< "hertzDMT: alpha = " << alpha_
        << " (eta = alpha sqrt(m* k_n), k_n = 2 E* sqrt(r* delta)) for the"
        << " dry restitution e = " << e_
        << "; critical reduced approach speed " << vCrit_
        << "; table of " << nIntervals + 1 << " speeds to " << tableSpan
        << " times it, interpolation error " << errorBound_
        << " (largest at its midpoints)" << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cohesionModels::hertzDMT::tabulate()
{
    // alpha from e and the critical reduced approach speed vc by
    // bisection, the effective restitution e_eff(v) on 129 speeds from vc
    // to 1e4 vc, evenly in q = sqrt(ln(v/vc)), where e_eff rises linearly
    // from zero; all by adaptive Dormand-Prince 5(4) integration of the
    // reduced contact
    alpha_ = tsujiAlpha(e_);
    const reducedContact contact(1, alpha_);
    vCrit_ = stickingSpeed(contact);

    auto direct = [&](const scalar v)
    {
        return contact.departure(v)/v;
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
}


Foam::scalar Foam::cohesionModels::hertzDMT::eEffInterpolated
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


void Foam::cohesionModels::hertzDMT::report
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
    msg << "hertzDMT: pair type r* = " << rEff << " m: Tabor parameter mu = "
        << mu;
    if (!noLoss_)
    {
        msg << ", critical normal approach speed "
            << vCrit_*speedUnit(mEff, rEff) << " m/s (m* = " << mEff
            << " kg)";
    }

    const bool outside = mu > maxDMTTabor;
    if (outside)
    {
        msg << "; mu > " << maxDMTTabor << ": outside DMT's range (Johnson &"
            << " Greenwood 1997: DMT below 0.1, JKR above 5), where the"
            << " pull-off force is between DMT's 2 pi w r* and JKR's"
            << " 1.5 pi w r*";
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cohesionModels::hertzDMT::tsujiAlpha(const scalar e)
{
    return dampingFor(e);
}


Foam::scalar Foam::cohesionModels::hertzDMT::speedUnit
(
    const scalar mEff,
    const scalar rEff
) const
{
    const scalar F = A_*rEff/(6*sqr(Dc_));
    const scalar K = (4.0/3.0)*EEff()*std::sqrt(rEff);
    const scalar delta0 = std::cbrt(sqr(F/K));
    return std::sqrt(F*delta0/mEff);
}


Foam::scalar Foam::cohesionModels::hertzDMT::taborParameter
(
    const scalar rEff
) const
{
    return hamakerTabor(A_, Dc_, EEff(), rEff);
}

Foam::cohesionModel::impulse Foam::cohesionModels::hertzDMT::Jnc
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
