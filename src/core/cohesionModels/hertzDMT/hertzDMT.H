/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cohesionModels::hertzDMT

Description
    The cohesive impulse that gives the hard sphere the normal outcome of a
    resolved head-on contact: Hertz elasticity, Tsuji's viscous damping and
    a DMT adhesion force while in contact,

        m* delta'' = -(4/3) E* sqrt(r*) delta^(3/2) - eta delta' + F,
        eta = alpha sqrt(m* k_n),  k_n = 2 E* sqrt(r* delta),
        F = A r* /(6 Dc^2),

    with delta the overlap, E* = E/(2 (1 - nu^2)) (two spheres of one
    material, as hamakerContact), k_n the Hertz tangent stiffness, and F
    the paper's Hamaker force at contact (Eq. 30), which is DMT's pull-off
    force 2 pi w r* with the work of adhesion w = A/(12 pi Dc^2). alpha is
    set so that without adhesion the restitution is the model's e (Hertz
    with this damping restitutes independently of speed).

    In units of the overlap delta0 = (F/K)^(2/3), K = (4/3) E* sqrt(r*), at
    which Hertz balances adhesion, and the speed V = sqrt(F delta0/m*), the
    contact is x'' = 1 - x^(3/2) - alpha sqrt(3/2) x^(1/4) x' (hertzForce):
    it depends on alpha alone. So once, at construction, alpha is found
    from e, the critical reduced approach speed vc below which the pair
    never separates, and the effective restitution e_eff(v) = departure
    speed/approach speed tabulated from vc to 1e4 vc (tabulatedContact). A
    collision interpolates the table, so that e_eff never leaves
    [0, e_eff(1e4 vc)] < e; the log gives the error measured against
    direct integration. Beyond the table the deficit e - e_eff falls as
    v^(-6/5).

    Head-on approach speed u = n.G0, v = u/V:
    - v > vc, the resolved contact separates: Jn,c = m* (e - e_eff) u, so
      that the law's departure normal speed e u - Jn,c/m* is e_eff u, never
      above e u; Eq. 20 never holds, so no repeat follows.
    - v <= vc, it sticks: Jn,c = m* (1 + e) u, which cancels Jn,a (Jn = 0:
      adhesion holds the pair against the whole repulsion) and passes Eq. 20
      by m* u. A sliding pair under the paper's Eq. 21 then repeats at the
      same approach speed, each repeat removing slip, until it sticks and
      agglomerates; with agglomeration off it leaves with its normal
      approach unchanged.
    Oblique impacts take the normal outcome of the head-on one; the
    tangential one follows the paper's friction law (Eq. 7) on the resolved
    contact's load, m* (1 + e_eff) u + 2 F t_c, the slider's of the soft
    sphere (tabulatedContact); a pair that sticks slides never. With
    frictionLoad hardSphere, on the cohesive load |Jn,a| + Jn,c instead.
    tc = 0: the impulse is not a force over a time.

    The Tabor parameter mu = (r* w^2/(E*^2 Dc^3))^(1/3) of each pair type
    (effective radius) is logged when a type first collides, with a warning
    when mu > 0.1, outside DMT's zone of Johnson & Greenwood's adhesion map
    (1997). With A = 0, or e = 1 (no damping: the constant force does no
    net work over the contact), every pair departs at e times its approach
    and Jn,c = 0.

Usage
    In cohesiveHardSphereCoeffs, or its walls dictionary:
    \verbatim
    cohesion        hertzDMT;
    hertzDMTCoeffs
    {
        A       1e-19;      // Hamaker constant [J], 0 or [1e-25, 1e-16]
        E       7e10;       // Young's modulus of the particles [Pa], [1e3, 1e13]
        nu      0.16;       // Poisson ratio [-], in (-1, 0.5)
        Dc      2e-10;      // surface separation at contact [m], [1e-11, 1e-8] (default)
        attractionTail off; // Eq. 28's Hamaker tail outside contact (default off)
        frictionLoad resolved; // resolved (default) | hardSphere: the friction's load
    }
    \endverbatim
    e of cohesiveHardSphereCoeffs (of walls, at a wall) must be in (0, 1]:
    no finite damping gives e = 0 (above alpha = 1.8 the dry contact creeps
    back to zero overlap without ever departing).

SourceFiles
    hertzDMT.C

See also
    Foam::tabulatedContact
    Foam::cohesionModels::hertzJKR
    Foam::cohesionModel
    Foam::cohesionModels::hamakerContact
    Foam::PairHertzDMT
    doc/cohesion.md

\*---------------------------------------------------------------------------*/

#ifndef hertzDMT_H
#define hertzDMT_H

#include "tabulatedContact.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{

/*---------------------------------------------------------------------------*\
                          Class hertzDMT Declaration
\*---------------------------------------------------------------------------*/

class hertzDMT
:
    public tabulatedContact
{
protected:

    // Protected Member Functions

        //- The reduced contact's departure speed and duration (hertzForce)
        virtual scalar departure
        (
            const scalar v,
            const scalar floor,
            scalar* duration = nullptr
        ) const;

        //- The damping's reduced net impulse over a contact (hertzForce)
        virtual scalar dampingImpulse() const;

        //- Outside DMT's range: mu > maxDMTTabor
        virtual bool outsideTaborRange
        (
            const scalar mu,
            OStringStream& msg
        ) const;


public:

    //- Runtime type information
    TypeName("hertzDMT");


    // Constructors

        //- Construct from the cohesiveHardSphereCoeffs dictionary
        hertzDMT
        (
            const dictionary& coeffs,
            const dictionary* particleMaterial
        );


    //- Destructor
    virtual ~hertzDMT() = default;


    // Member Functions

        //- Speed unit V = sqrt(F delta0/m*) of a pair [m/s]
        virtual scalar speedUnit(const scalar mEff, const scalar rEff) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace cohesionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
