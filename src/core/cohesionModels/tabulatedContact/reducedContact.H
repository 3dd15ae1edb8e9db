/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::reducedContact

Description
    A resolved head-on contact in its own units, x'' = accel(x, x'), from
    first touch (x = 0) at approach speed v to departure, when the overlap
    x falls back to the contact's end moving out: adaptive Dormand-Prince
    5(4) integration, relative tolerance 1e-10 on the overlap and the speed,
    the departing step landed on the end by Newton on its size.

    The contact (Force) gives
    - accel(x, u): the acceleration, continued past the end for the stages
      of a step that lands beyond it;
    - energy2(x, u): twice its energy over the end's, which damping only
      lowers: a bound on the square of the departure speed;
    - end(): the overlap at which the pair departs (0: Hertz and DMT; the
      neck's breaking point below 0: JKR).
    The contact's duration, from first touch to departure, is the sum of
    its steps: no extra equation.
    Near x = 0 and the end a contact's acceleration may be singular in its
    derivative (x^(1/4), the neck's sqrt): the first step is tiny, and a
    step moving out goes at most half the way left to the end.

SourceFiles
    reducedContact.H

See also
    Foam::tabulatedContact
    Foam::cohesionModels::hertzDMT
    Foam::cohesionModels::hertzJKR

\*---------------------------------------------------------------------------*/

#ifndef reducedContact_H
#define reducedContact_H

#include "error.H"
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class reducedContact Declaration
\*---------------------------------------------------------------------------*/

template<class Force>
class reducedContact
{
    const Force& force_;

    //- Relative tolerance of a step, on the contact's overlap and speed
    static constexpr scalar tolerance = 1e-10;

    static constexpr label maxSteps = 100000;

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
            ku[i] = force_.accel(xi, ui);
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

    //- The speed at the end of the step from (x, u) that crosses it within
    //  h (to xOver), and the size of the step that lands there
    scalar landingSpeed
    (
        const scalar x,
        const scalar u,
        const scalar h,
        const scalar xOver,
        const scalar xScale,
        scalar& landing
    ) const
    {
        // Newton on the step size, kept in the bracket [lo, hi]
        const scalar xEnd = force_.end();
        scalar lo = 0, hi = h, hh = h*(x - xEnd)/(x - xOver);
        scalar xe = 0, ue = u, ex, eu;
        for (label iter = 0; iter < 100; ++iter)
        {
            step(x, u, hh, xe, ue, ex, eu);
            if (std::abs(xe - xEnd) <= 1e-15*xScale)
            {
                break;
            }
            (xe - xEnd > 0 ? lo : hi) = hh;
            const scalar newton = ue < 0 ? hh - (xe - xEnd)/ue : lo;
            hh = (lo < newton && newton < hi) ? newton : 0.5*(lo + hi);
        }
        landing = hh;
        return ue;
    }


public:

    explicit reducedContact(const Force& force)
    :
        force_(force)
    {}

    //- Departure speed of a contact that starts at approach speed v; 0 as
    //  soon as the energy shows that it will be below floor (floor 0: the
    //  pair is bound and sticks). With duration, its time in contact
    //  there, if it departs
    scalar departure
    (
        const scalar v,
        const scalar floor = 0,
        scalar* duration = nullptr
    ) const
    {
        const scalar uScale = std::max(v, scalar(1));
        const scalar xScale = std::pow(uScale, 0.8);
        const scalar xEnd = force_.end();

        scalar x = 0, u = v, t = 0;

        // Start tiny, and let the step grow
        scalar h = 1e-10*xScale/uScale;

        for (label stepi = 0; stepi < maxSteps; )
        {
            // Moving out, at most half the way left to the end a step, so
            // that the step that lands there is tiny
            if (u < 0 && x - xEnd > 1e-13*xScale)
            {
                h = std::min(h, 0.5*(x - xEnd)/(-u));
            }

            scalar x5, u5, ex, eu;
            step(x, u, h, x5, u5, ex, eu);
            const scalar err = std::max
            (
                std::abs(ex)/(tolerance*xScale),
                std::abs(eu)/(tolerance*uScale)
            );

            if (err <= 1)
            {
                if (x5 - xEnd <= 0)
                {
                    scalar landing = 0;
                    const scalar away =
                        -landingSpeed(x, u, h, x5, xScale, landing);
                    if (duration)
                    {
                        *duration = t + landing;
                    }
                    return away;
                }
                x = x5;
                u = u5;
                t += h;
                ++stepi;

                // Damping only removes energy
                if (force_.energy2(x, u) < floor*floor)
                {
                    return 0;
                }
            }

            // The usual controller, growth and shrinking bounded
            h *=
                err > 0
              ? std::min(5.0, std::max(0.2, 0.9*std::pow(err, -0.2)))
              : 5;
        }

        FatalErrorInFunction
            << "The resolved contact at reduced approach speed " << v
            << " did not end in " << maxSteps << " steps" << nl
            << exit(FatalError);
        return 0;
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
