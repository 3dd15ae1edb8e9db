/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cohesionModels::hertzJKR

Description
    The cohesive impulse that gives the hard sphere the normal outcome of a
    resolved head-on JKR contact (Johnson, Kendall & Roberts 1971): an
    elastic contact of radius a under adhesion, with Tsuji's viscous
    damping as hertzDMT's,

        m* delta'' = -F(a) - eta delta',  eta = alpha sqrt(m* k_n),
        F(a) = 4 E* a^3/(3 r*) - sqrt(8 pi w E* a^3),
        delta(a) = a^2/r* - sqrt(2 pi w a/E*),  k_n = 2 E* a,

    with the work of adhesion w = A/(12 pi Dc^2) (hertzDMT's: the DMT
    pull-off 2 pi w r* is the paper's A r* /(6 Dc^2)), E* as hamakerContact's
    and alpha set so that without adhesion the restitution is the model's
    e. The contact forms at first touch, the neck then pulling the pair in
    (a jumps to (2 pi w r*^2/E*)^(1/3), F to -(8/9) of the pull-off force
    1.5 pi w r*), and breaks on the way out where the overlap is least,
    delta_c = -3 a_c^2/r*, a_c = (pi w r*^2/(8 E*))^(1/3): the pair departs
    at its speed there. The neck's pull from delta = 0 to delta_c is lost
    to the rebound, so the contact sticks below a critical speed even
    without damping (e = 1): the hysteresis that DMT lacks. It is JKR's
    range of the Tabor parameter, mu > 5 (Johnson & Greenwood 1997):
    large, soft or strongly adhering spheres.

    In units of the radius at no load a0 = (9 pi w r*^2/(2 E*))^(1/3), the
    overlap a0^2/r*, the pull-off force and the speed
    V = sqrt(1.5 pi w a0^2/m*), the contact depends on alpha alone
    (jkrForce): it is tabulated once, at construction, as hertzDMT's
    (tabulatedContact), and a collision interpolates it.

    Head-on approach speed u = n.G0, v = u/V:
    - v > vc, the resolved contact separates: Jn,c = m* (e - e_eff) u;
    - v <= vc, it sticks: Jn,c = m* (1 + e) u (Jn = 0).
    At e = 1, e_eff = sqrt(1 - (vc/v)^2), vc^2 twice the neck's work over
    m* V^2. With A = 0 every pair departs at e times its approach.
    The friction acts on the resolved contact's load (tabulatedContact),
    the soft sphere's |F_ne + 2 F_c| over the contact: here the damping,
    which holds the stretched neck, leaves J_d = -0.2132 alpha sqrt(6)
    m* V to the repulsion.

Usage
    In cohesiveHardSphereCoeffs, or its walls dictionary:
    \verbatim
    cohesion        hertzJKR;
    hertzJKRCoeffs
    {
        A       1e-19;      // Hamaker constant [J], 0 or [1e-25, 1e-16]
        E       7e10;       // Young's modulus of the particles [Pa], [1e3, 1e13]
        nu      0.16;       // Poisson ratio [-], in (-1, 0.5)
        Dc      2e-10;      // surface separation at contact [m], [1e-11, 1e-8] (default)
        attractionTail off; // Eq. 28's Hamaker tail outside contact (default off)
        frictionLoad resolved; // resolved (default) | hardSphere: the friction's load
    }
    \endverbatim
    e of cohesiveHardSphereCoeffs (of walls, at a wall) must be in (0, 1].

SourceFiles
    hertzJKR.C

See also
    Foam::tabulatedContact
    Foam::cohesionModels::hertzDMT
    doc/cohesion.md

\*---------------------------------------------------------------------------*/

#ifndef hertzJKR_H
#define hertzJKR_H

#include "tabulatedContact.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{

/*---------------------------------------------------------------------------*\
                          Class hertzJKR Declaration
\*---------------------------------------------------------------------------*/

class hertzJKR
:
    public tabulatedContact
{
protected:

    // Protected Member Functions

        //- The reduced contact's departure speed and duration (jkrForce)
        virtual scalar departure
        (
            const scalar v,
            const scalar floor,
            scalar* duration = nullptr
        ) const;

        //- The damping's reduced net impulse over a contact (jkrForce)
        virtual scalar dampingImpulse() const;

        //- Outside JKR's range: mu < minJKRTabor
        virtual bool outsideTaborRange
        (
            const scalar mu,
            OStringStream& msg
        ) const;


public:

    //- Runtime type information
    TypeName("hertzJKR");


    // Constructors

        //- Construct from the cohesiveHardSphereCoeffs dictionary
        hertzJKR
        (
            const dictionary& coeffs,
            const dictionary* particleMaterial
        );


    //- Destructor
    virtual ~hertzJKR() = default;


    // Member Functions

        //- Speed unit V = sqrt(1.5 pi w a0^2/m*) of a pair [m/s]
        virtual scalar speedUnit(const scalar mEff, const scalar rEff) const;

        //- JKR's adhesion deforms the contact
        virtual bool deformingAdhesion() const
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace cohesionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
