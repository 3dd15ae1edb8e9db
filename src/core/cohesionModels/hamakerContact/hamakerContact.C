/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hamakerContact.H"
#include "coeffReaders.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{
    defineTypeNameAndDebug(hamakerContact, 0);
    addToRunTimeSelectionTable(cohesionModel, hamakerContact, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cohesionModels::hamakerContact::hamakerContact
(
    const dictionary& coeffs,
    const dictionary* particleMaterial
)
:
    cohesionModel(coeffs, typeName),
    A_(0),
    EEff_(0),
    Dc_(0),
    Ct_(0)
{
    // Read in the body: all five come from one sub-dictionary
    using namespace coeffReaders;
    const dictionary& dict = coeffDict();

    checkKeys(dict, {"A", "E", "nu", "Dc", "Ct"});

    const hamakerCoeffs h(readHamaker(particleMaterial));
    A_ = h.A;
    EEff_ = h.EEff;
    Dc_ = h.Dc;

    // The paper fixes it, and Dc's 0.2 nm: 1.43
    Ct_ = getScalarOrDefault(dict, "Ct", 1.43, closed(1e-2, 1e2));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::cohesionModel::impulse Foam::cohesionModels::hamakerContact::Jnc
(
    const scalar mEff,
    const scalar rEff,
    const scalar nG0
) const
{
    const scalar tc =
        Ct_*pow(sqr(mEff)/(sqr(EEff())*rEff*nG0), 0.2);

    const scalar F = A_*rEff/(6*sqr(Dc_));

    return impulse{tc*F, tc, hardSphereLoad};
}


Foam::scalar Foam::cohesionModels::hamakerContact::taborParameter
(
    const scalar rEff
) const
{
    return hamakerTabor(A_, Dc_, EEff(), rEff);
}


// ************************************************************************* //
