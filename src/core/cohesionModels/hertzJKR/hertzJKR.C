/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hertzJKR.H"
#include "reducedContact.H"
#include "reducedForces.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{
    defineTypeNameAndDebug(hertzJKR, 0);
    addToRunTimeSelectionTable(cohesionModel, hertzJKR, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cohesionModels::hertzJKR::hertzJKR
(
    const dictionary& coeffs,
    const dictionary* particleMaterial
)
:
    tabulatedContact(coeffs, particleMaterial, typeName)
{
    // The neck's hysteresis sticks slow pairs without damping too
    tabulate(A() == 0, "no adhesion (A = 0)", "k_n = 2 E* a");
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::scalar Foam::cohesionModels::hertzJKR::departure
(
    const scalar v,
    const scalar floor,
    scalar* duration
) const
{
    const jkrForce contact(alpha());
    return reducedContact<jkrForce>(contact).departure(v, floor, duration);
}


Foam::scalar Foam::cohesionModels::hertzJKR::dampingImpulse() const
{
    return jkrForce(alpha()).dampingImpulse();
}


bool Foam::cohesionModels::hertzJKR::outsideTaborRange
(
    const scalar mu,
    OStringStream& msg
) const
{
    if (mu >= minJKRTabor)
    {
        return false;
    }
    msg << "; mu < " << minJKRTabor << ": outside JKR's range (Johnson &"
        << " Greenwood 1997: JKR above 5, DMT below 0.1), where the"
        << " pull-off force is between JKR's 1.5 pi w r* and DMT's"
        << " 2 pi w r*";
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cohesionModels::hertzJKR::speedUnit
(
    const scalar mEff,
    const scalar rEff
) const
{
    using constant::mathematical::pi;
    const scalar w = A()/(12*pi*sqr(Dc()));
    const scalar a0 = std::cbrt(4.5*pi*w*sqr(rEff)/EEff());
    return std::sqrt(1.5*pi*w*sqr(a0)/mEff);
}


// ************************************************************************* //
