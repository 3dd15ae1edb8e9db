/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "constantImpulse.H"
#include "coeffReaders.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{
    defineTypeNameAndDebug(constantImpulse, 0);
    addToRunTimeSelectionTable(cohesionModel, constantImpulse, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cohesionModels::constantImpulse::constantImpulse
(
    const dictionary& coeffs,
    const dictionary*
)
:
    cohesionModel(coeffs, typeName),
    Jnc_(0)
{
    const dictionary& dict = coeffDict();
    coeffReaders::checkKeys(dict, {"Jnc"});
    // 1 N s stops a 1 kg sphere at 1 m/s: far beyond any cloud's sticking
    Jnc_ = coeffReaders::getScalar(dict, "Jnc", coeffReaders::closed(0, 1));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::cohesionModel::impulse Foam::cohesionModels::constantImpulse::Jnc
(
    const scalar,
    const scalar,
    const scalar
) const
{
    return impulse{Jnc_, 0, hardSphereLoad};
}


// ************************************************************************* //
