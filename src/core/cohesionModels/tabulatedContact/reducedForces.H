/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    The reduced head-on contacts that reducedContact integrates:

    - hertzForce: Hertz with a constant DMT pull a (1, or 0: dry),
        x'' = a - x^(3/2) - beta x^(1/4) x',  beta = alpha sqrt(3/2),
      in units of the overlap delta0 = (F/K)^(2/3), K = (4/3) E* sqrt(r*),
      and the speed sqrt(F delta0/m*); it ends at x = 0.
    - jkrForce: Johnson, Kendall and Roberts' contact of radius a,
        x'' = -(4 s^6 - 4 s^3) - alpha sqrt(6) s x',  x = s^4 - (2/3) s,
      with s = sqrt(a/a0), a0 = (9 pi w r*^2/(2 E*))^(1/3) the radius at no
      load, x the overlap over a0^2/r*, forces over the pull-off 1.5 pi w
      r*, speeds over sqrt(1.5 pi w a0^2/m*); the damping's stiffness is
      the contact's, k_n = 2 E* a. It forms at x = 0 with s^3 = 2/3 and
      breaks where the overlap is least, s^3 = 1/6: x = -(1/2) 6^(-1/3),
      three times the breaking radius squared over r* (Johnson 1985).

    Each gives dampingImpulse(): the damping's net impulse, repulsion
    positive, over a whole contact from x = 0 to its end. The damping is a
    function of x times x', so the impulse is an integral over x alone: 0
    for a contact that ends where it began, negative (it holds the pair)
    for JKR's, which ends stretched.

\*---------------------------------------------------------------------------*/

#ifndef reducedForces_H
#define reducedForces_H

#include "scalar.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

struct hertzForce
{
    scalar a;
    scalar beta;

    hertzForce(const scalar pull, const scalar alpha)
    :
        a(pull),
        beta(alpha*std::sqrt(1.5))
    {}

    scalar accel(const scalar x, const scalar u) const
    {
        // Stages of a step that ends past x = 0 see the pull alone
        if (x <= 0)
        {
            return a;
        }
        const scalar r = std::sqrt(x);
        return a - x*r - beta*std::sqrt(r)*u;
    }

    //- Twice the energy: kinetic, elastic and the pull's
    scalar energy2(const scalar x, const scalar u) const
    {
        return u*u + 0.8*x*x*std::sqrt(x) - 2*a*x;
    }

    scalar end() const
    {
        return 0;
    }

    scalar dampingImpulse() const
    {
        return 0;
    }
};


struct jkrForce
{
    scalar alpha6;

    //- s, the overlap and the potential at the breaking point
    scalar sBreak;
    scalar xBreak;
    scalar potentialBreak;

    explicit jkrForce(const scalar alpha)
    :
        alpha6(alpha*std::sqrt(6.0)),
        sBreak(std::cbrt(1.0/6)),
        xBreak(-0.5*sBreak),
        potentialBreak(potential(sBreak))
    {}

    //- s of the overlap x on the branch s >= sBreak: Newton from above the
    //  root (x(s) is convex, so the iterates fall to it)
    scalar s(const scalar x) const
    {
        if (x <= xBreak)
        {
            return sBreak;
        }
        const scalar t = std::sqrt(std::sqrt(std::max(x, scalar(0)) + 1));
        scalar si = t + 1;
        for (int iter = 0; iter < 200; ++iter)
        {
            const scalar s3 = si*si*si;
            const scalar step = (s3*si - (2.0/3)*si - x)/(4*s3 - 2.0/3);
            si = std::max(si - step, sBreak);
            if (step <= 1e-15*si)
            {
                break;
            }
        }
        return si;
    }

    //- The potential of the repulsion, int F dx, as a function of s
    static scalar potential(const scalar s)
    {
        const scalar s2 = s*s;
        const scalar s4 = s2*s2;
        return 1.6*s4*s4*s2 - (8.0/3)*s4*s2*s + (2.0/3)*s4;
    }

    scalar accel(const scalar x, const scalar u) const
    {
        const scalar si = s(x);
        const scalar s3 = si*si*si;
        return -(4*s3*s3 - 4*s3) - alpha6*si*u;
    }

    //- Twice the energy over the breaking point's
    scalar energy2(const scalar x, const scalar u) const
    {
        return u*u + 2*(potential(s(x)) - potentialBreak);
    }

    scalar end() const
    {
        return xBreak;
    }

    //- alpha sqrt(6) int s dx from first touch, s^3 = 2/3, to the break,
    //  with int s dx = int s (4 s^3 - 2/3) ds = 0.8 s^5 - s^2/3
    scalar dampingImpulse() const
    {
        auto primitive = [](const scalar s)
        {
            return 0.8*std::pow(s, 5) - s*s/3;
        };
        return alpha6*(primitive(sBreak) - primitive(std::cbrt(2.0/3)));
    }
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
