/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "WallLaws.H"
#include "wallPolyPatch.H"
#include "HashTable.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::WallLaws<CloudType>::read
(
    const subModelBase& model,
    const bool handOff
)
{
    const polyBoundaryMesh& patches = cloud_.mesh().boundaryMesh();
    patchLaw_.setSize(patches.size(), label(-1));

    const dictionary* walls =
        model.coeffDict().findDict("walls", keyType::LITERAL);
    if (!walls)
    {
        Info<< "    cohesiveHardSphere: no walls dictionary: smooth elastic"
            << " walls (restitution 1, no friction, no adhesion), as the"
            << " paper's" << endl;
        return;
    }

    if (!handOff)
    {
        const dictionary& models = cloud_.subModelProperties();
        FatalIOErrorInFunction(models)
            << "Bad value of keyword 'patchInteractionModel' in dictionary "
            << models.name() << ": patchInteractionModel = "
            << models.get<word>("patchInteractionModel")
            << " would apply a wall law of its own where a particle's centre"
            << " reaches a wall within a step, beside the walls law of "
            << walls->name() << "; use patchInteractionModel"
            << " cohesiveHardSphere, which hands those hits to the walls"
            << " law" << nl << exit(FatalIOError);
    }

    // Every override names a wall patch or a group of wall patches
    wordList wallPatchNames;
    for (const polyPatch& pp : patches)
    {
        if (isA<wallPolyPatch>(pp))
        {
            wallPatchNames.append(pp.name());
        }
    }
    const dictionary* overrides = walls->findDict("patches", keyType::LITERAL);
    if (overrides)
    {
        for (const entry& e : *overrides)
        {
            bool named = false;
            for (const polyPatch& pp : patches)
            {
                named = named
                 || (
                        isA<wallPolyPatch>(pp)
                     && (pp.name() == e.keyword() || pp.inGroup(e.keyword()))
                    );
            }
            if (!named || !e.isDict())
            {
                FatalIOErrorInFunction(*overrides)
                    << "Bad entry '" << e.keyword() << "' in dictionary "
                    << overrides->name() << ": it must be a dictionary named"
                    << " after a wall patch or a group of wall patches; the"
                    << " wall patches are " << wallPatchNames << nl
                    << exit(FatalIOError);
            }
        }
    }

    // The plane of a 2-D mesh, in which the walls tilt
    vector planeNormal(Zero);
    if (cloud_.mesh().nSolutionD() == 2)
    {
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (cloud_.mesh().solutionD()[d] < 0)
            {
                planeNormal[d] = 1;
            }
        }
    }

    // One law for the walls dictionary, one for each override in use
    HashTable<label, word> lawOf;
    auto lawFor = [&](const dictionary& coeffs)
    {
        label lawi = lawOf.lookup(coeffs.name(), -1);
        if (lawi < 0)
        {
            lawi = laws_.size();
            laws_.append
            (
                new cohesiveHardSphereWallLaw
                (
                    coeffs,
                    model.coeffDict(),
                    cloud_.constProps().dict(),
                    planeNormal
                )
            );
            lawOf.insert(coeffs.name(), lawi);
        }
        return lawi;
    };
    lawFor(cohesiveHardSphereWallLaw::coeffsFor(*walls, word::null, wordList()));

    for (const polyPatch& pp : patches)
    {
        if (isA<wallPolyPatch>(pp))
        {
            const dictionary coeffs
            (
                cohesiveHardSphereWallLaw::coeffsFor
                (
                    *walls,
                    pp.name(),
                    pp.inGroups()
                )
            );
            const label lawi = lawFor(coeffs);
            patchLaw_[pp.index()] = lawi;
            const cohesiveHardSphereWallLaw& law = laws_[lawi];
            Info<< "    cohesiveHardSphere: wall " << pp.name() << ": e "
                << law.e() << ", f " << law.f() << ", cohesion "
                << coeffs.get<word>("cohesion") << ", roughness "
                << law.roughness()*180/constant::mathematical::pi
                << " deg (" << coeffs.name() << ")" << endl;
        }
    }

    bool rough = false;
    for (const cohesiveHardSphereWallLaw& law : laws_)
    {
        rough = rough || law.roughness() > 0;
    }
    if (rough)
    {
        roughnessSeed_ = walls->get<label>("seed", keyType::LITERAL);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::WallLaws<CloudType>::WallLaws
(
    const subModelBase& model,
    const CloudType& cloud,
    const bool handOff
)
:
    cloud_(cloud),
    laws_(),
    patchLaw_(),
    roughnessSeed_(0)
{
    read(model, handOff);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::labelList Foam::WallLaws<CloudType>::depositingPatches() const
{
    DynamicList<label> patches;
    forAll(patchLaw_, patchi)
    {
        const label lawi = patchLaw_[patchi];
        if (lawi >= 0 && laws_[lawi].deposition())
        {
            patches.append(patchi);
        }
    }
    return labelList(patches);
}


template<class CloudType>
Foam::labelList Foam::WallLaws<CloudType>::wallPatches() const
{
    DynamicList<label> walls;
    for (const polyPatch& patch : cloud_.mesh().boundaryMesh())
    {
        if (isA<wallPolyPatch>(patch))
        {
            walls.append(patch.index());
        }
    }
    return labelList(walls);
}


// ************************************************************************* //
