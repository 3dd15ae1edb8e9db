/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cohesionModel.H"
#include "coeffReaders.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::wordList Foam::cohesionModel::lawNames()
{
    return dictionaryConstructorTablePtr_->sortedToc();
}


Foam::autoPtr<Foam::cohesionModel> Foam::cohesionModel::New
(
    const dictionary& coeffs,
    const dictionary* particleMaterial
)
{
    coeffReaders::checkPrimitive(coeffs, "cohesion");
    const word lawName(coeffs.get<word>("cohesion", keyType::LITERAL));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(lawName);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            coeffs,
            "cohesion",
            lawName,
            *dictionaryConstructorTablePtr_
        )   << "Bad value of keyword 'cohesion' in dictionary "
            << coeffs.name() << ": cohesion = " << lawName << nl
            << exit(FatalIOError);
    }

    Info<< "Selecting cohesion model " << lawName << endl;

    return autoPtr<cohesionModel>(cstrIter()(coeffs, particleMaterial));
}


// ************************************************************************* //
