/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cohesionModel.H"
#include "mathematicalConstants.H"
#include "coeffReaders.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(cohesionModel, 0);
    defineRunTimeSelectionTable(cohesionModel, dictionary);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::dictionary& Foam::cohesionModel::lawCoeffs
(
    const dictionary& coeffs,
    const word& lawName
)
{
    const word dictName(lawName + "Coeffs");
    const dictionary* dictPtr = coeffs.findDict(dictName, keyType::LITERAL);

    if (!dictPtr)
    {
        FatalIOErrorInFunction(coeffs)
            << "cohesion " << lawName << " needs the sub-dictionary "
            << dictName << " in " << coeffs.name() << nl
            << exit(FatalIOError);
    }
    return *dictPtr;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cohesionModel::cohesionModel
(
    const dictionary& coeffs,
    const word& type
)
:
    coeffDict_(lawCoeffs(coeffs, type))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //


Foam::scalar Foam::cohesionModel::effectiveModulus
(
    const scalar E,
    const scalar nu
)
{
    return E/(2*(1 - sqr(nu)));
}


Foam::scalar Foam::cohesionModel::contactModulus
(
    const scalar E,
    const scalar nu,
    const dictionary* particleMaterial
)
{
    if (!particleMaterial)
    {
        return effectiveModulus(E, nu);
    }

    using namespace coeffReaders;
    const scalar Ep =
        getScalar(*particleMaterial, "youngsModulus", youngsModulusRange());
    const scalar nup =
        getScalar(*particleMaterial, "poissonsRatio", open(-1, 0.5));

    return 1/((1 - sqr(nu))/E + (1 - sqr(nup))/Ep);
}


Foam::cohesionModel::hamakerCoeffs Foam::cohesionModel::readHamaker
(
    const dictionary* particleMaterial
) const
{
    using namespace coeffReaders;
    const dictionary& dict = coeffDict();

    hamakerCoeffs h;
    h.A = getScalar(dict, "A", hamakerRange());
    const scalar E = getScalar(dict, "E", youngsModulusRange());
    const scalar nu = getScalar(dict, "nu", open(-1, 0.5));
    h.EEff = contactModulus(E, nu, particleMaterial);
    h.Dc = getScalarOrDefault(dict, "Dc", 2e-10, contactSeparationRange());
    return h;
}


Foam::scalar Foam::cohesionModel::hamakerTabor
(
    const scalar A,
    const scalar Dc,
    const scalar EEff,
    const scalar rEff
)
{
    const scalar w = A/(12*constant::mathematical::pi*sqr(Dc));
    return cbrt(rEff*sqr(w)/(sqr(EEff)*pow3(Dc)));
}


// ************************************************************************* //
