/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hertzDMT.H"
#include "reducedContact.H"
#include "reducedForces.H"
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


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cohesionModels::hertzDMT::hertzDMT
(
    const dictionary& coeffs,
    const dictionary* particleMaterial
)
:
    tabulatedContact(coeffs, particleMaterial, typeName)
{
    // The constant pull does no net work over an undamped contact
    tabulate
    (
        A() == 0 || e() == 1,
        A() == 0 ? "no adhesion (A = 0)" : "no damping (e = 1)",
        "k_n = 2 E* sqrt(r* delta)"
    );
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::scalar Foam::cohesionModels::hertzDMT::departure
(
    const scalar v,
    const scalar floor,
    scalar* duration
) const
{
    const hertzForce contact(1, alpha());
    return reducedContact<hertzForce>(contact).departure(v, floor, duration);
}


Foam::scalar Foam::cohesionModels::hertzDMT::dampingImpulse() const
{
    return hertzForce(1, alpha()).dampingImpulse();
}


bool Foam::cohesionModels::hertzDMT::outsideTaborRange
(
    const scalar mu,
    OStringStream& msg
) const
{
    if (mu <= maxDMTTabor)
    {
        return false;
    }
    msg << "; mu > " << maxDMTTabor << ": outside DMT's range (Johnson &"
        << " Greenwood 1997: DMT below 0.1, JKR above 5), where the"
        << " pull-off force is between DMT's 2 pi w r* and JKR's"
        << " 1.5 pi w r*";
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cohesionModels::hertzDMT::speedUnit
(
    const scalar mEff,
    const scalar rEff
) const
{
    const scalar F = A()*rEff/(6*sqr(Dc()));
    const scalar K = (4.0/3.0)*EEff()*std::sqrt(rEff);
    const scalar delta0 = std::cbrt(sqr(F/K));
    return std::sqrt(F*delta0/mEff);
}


// ************************************************************************* //
