/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cohesiveHardSphereWallLaw.H"
#include "coeffReaders.H"
#include "Pair.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::cohesiveHardSphereWallLaw::checkParticleMaterial
(
    const dictionary& pairCoeffs,
    const dictionary& material
)
{
    coeffReaders::checkPrimitive(pairCoeffs, "cohesion");
    const word law(pairCoeffs.get<word>("cohesion", keyType::LITERAL));
    const dictionary* lawDict =
        pairCoeffs.findDict(law + "Coeffs", keyType::LITERAL);
    if (!lawDict)
    {
        return;
    }

    const Pair<word> keys[] =
        {{"E", "youngsModulus"}, {"nu", "poissonsRatio"}};
    for (const Pair<word>& key : keys)
    {
        if
        (
            !lawDict->found(key.first(), keyType::LITERAL)
         || !material.found(key.second(), keyType::LITERAL)
        )
        {
            continue;
        }
        const scalar pair = lawDict->get<scalar>(key.first(), keyType::LITERAL);
        coeffReaders::checkPrimitive(material, key.second());
        const scalar cloud =
            material.get<scalar>(key.second(), keyType::LITERAL);
        if (mag(pair - cloud) > 1e-9*max(mag(pair), mag(cloud)))
        {
            FatalIOErrorInFunction(material)
                << "The particles' " << key.second() << " = " << cloud
                << " in " << material.name() << " disagrees with "
                << key.first() << " = " << pair << " in " << lawDict->name()
                << ": the wall law takes the particles' material from the"
                << " cloud's constantProperties; give them one value" << nl
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cohesiveHardSphereWallLaw::cohesiveHardSphereWallLaw
(
    const dictionary& wallCoeffs,
    const dictionary& pairCoeffs,
    const dictionary& material,
    const vector& planeNormal
)
:
    e_(0),
    f_(0),
    deposition_(false),
    tangentialCriterion_
    (
        coeffReaders::getChoice
        (
            pairCoeffs,
            "tangentialCriterion",
            cohesiveHardSphereLaw::tangentialCriterionNames
        )
    ),
    roughness_(0),
    planeNormal_(planeNormal),
    cohesion_()
{
    using namespace coeffReaders;

    checkKeys(wallCoeffs, keywords(true));

    e_ = getScalar(wallCoeffs, "e", closed(0, 1));
    f_ = getScalar(wallCoeffs, "f", atLeast(0));

    deposition_ = getSwitch(wallCoeffs, "deposition");

    roughness_ =
        getScalar(wallCoeffs, "roughness", closed(0, 90))
       *constant::mathematical::pi/180;

    checkParticleMaterial(pairCoeffs, material);

    cohesion_ = cohesionModel::New(wallCoeffs, &material);
}


// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

Foam::wordList Foam::cohesiveHardSphereWallLaw::keywords(const bool withPatches)
{
    wordList keys({"e", "f", "cohesion", "deposition", "roughness"});
    if (withPatches)
    {
        keys.append("patches");
        keys.append("seed");
    }
    for (const word& law : cohesionModel::lawNames())
    {
        keys.append(law + "Coeffs");
    }
    return keys;
}


Foam::dictionary Foam::cohesiveHardSphereWallLaw::coeffsFor
(
    const dictionary& walls,
    const word& patchName,
    const wordList& groups
)
{
    dictionary coeffs(walls);
    coeffs.remove("patches");

    const entry* patchesEntry = walls.findEntry("patches", keyType::LITERAL);
    if (!patchesEntry)
    {
        return coeffs;
    }
    if (!patchesEntry->isDict())
    {
        FatalIOErrorInFunction(walls)
            << "Bad value of keyword 'patches' in dictionary " << walls.name()
            << ": patches must be a dictionary of overrides by wall patch"
            << " or group" << nl << exit(FatalIOError);
    }
    const dictionary* patches = &patchesEntry->dict();

    // Every override is checked, used here or not
    for (const entry& e : *patches)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(*patches)
                << "Bad entry '" << e.keyword() << "' in dictionary "
                << patches->name() << ": an override must be a dictionary of"
                << " the wall law's keywords" << nl << exit(FatalIOError);
        }
        coeffReaders::checkKeys(e.dict(), keywords(false));
    }

    const dictionary* over = patches->findDict(patchName, keyType::LITERAL);
    for (const word& group : groups)
    {
        if (over)
        {
            break;
        }
        over = patches->findDict(group, keyType::LITERAL);
    }

    if (over)
    {
        coeffs.merge(*over);
        coeffs.name() = over->name();
    }
    return coeffs;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::cohesiveHardSphereWallLaw::outcome
Foam::cohesiveHardSphereWallLaw::exchanges
(
    const sphere& p,
    const vector& n
) const
{
    outcome result;
    static_cast<cohesiveHardSphereLaw::immovableOutcome&>(result) =
        cohesiveHardSphereLaw::collideImmovable
        (
            p,
            n,
            p.r,
            e_,
            f_,
            *cohesion_,
            tangentialCriterion_
        );
    result.nWall = n;
    return result;
}


Foam::vector Foam::cohesiveHardSphereWallLaw::virtualNormal
(
    const sphere& p,
    const vector& n,
    normalDeviates& deviates
) const
{
    // The plane of impact: n and the particle's slip along the wall, or
    // with none the mesh's plane (2-D) or any (3-D)
    const vector Ut(p.U - (p.U & n)*n);
    vector t;
    if (mag(Ut) > 1e-12*mag(p.U))
    {
        t = Ut/mag(Ut);
    }
    else
    {
        t = planeNormal_ ^ n;
        if (!(mag(t) > 0.5))
        {
            t = n ^ (mag(n.x()) < 0.9 ? vector(1, 0, 0) : vector(0, 1, 0));
        }
        t /= mag(t);
    }
    const vector b(n ^ t);
    const bool twoD = magSqr(planeNormal_) > 0;
    const scalar quarter = 0.5*constant::mathematical::pi;

    for (label draw = 0; draw < 1000; ++draw)
    {
        const scalar gamma1 = roughness_*deviates.next();
        const scalar gamma2 = twoD ? 0 : roughness_*deviates.next();
        if (mag(gamma1) >= quarter || mag(gamma2) >= quarter)
        {
            continue;
        }
        vector nv(n + std::tan(gamma1)*t + std::tan(gamma2)*b);
        nv /= mag(nv);

        // The shadow effect: a virtual wall the particle cannot see
        if ((p.U & nv) > 0)
        {
            return nv;
        }
    }
    return n;
}


Foam::cohesiveHardSphereWallLaw::outcome
Foam::cohesiveHardSphereWallLaw::collide
(
    const sphere& p,
    const vector& n,
    normalDeviates* deviates
) const
{
    if (roughness_ > 0 && !deviates)
    {
        FatalErrorInFunction
            << "A rough wall needs its deviates" << exit(FatalError);
    }

    vector nLast(roughness_ > 0 ? virtualNormal(p, n, *deviates) : n);
    outcome result(exchanges(p, nLast));

    // A virtual wall may leave the particle approaching the real one: it
    // meets another at once
    for
    (
        label contact = 1;
        roughness_ > 0 && !result.captured && (result.p.U & n) > 0;
        ++contact
    )
    {
        if (contact == maxVirtualContacts)
        {
            result.p.U -= 2*(result.p.U & n)*n;
            break;
        }
        nLast = virtualNormal(result.p, n, *deviates);
        const outcome next(exchanges(result.p, nLast));
        result.captured = next.captured;
        result.add(next);
        result.repeats += next.repeats;
        result.p = next.p;
    }

    // Held by the wall but not fixed to it: it keeps moving along the
    // wall, no longer into it (a deposit stops where it touched). A rough
    // wall's capturing exchange may leave it approaching the virtual wall
    // it met (by up to Jn,c/m): that approach goes first, or removing the
    // real wall's alone would leave it sliding faster than it came
    if (result.captured && !deposition_)
    {
        if (roughness_ > 0)
        {
            const scalar uv = result.p.U & nLast;
            if (uv > 0)
            {
                result.p.U -= uv*nLast;
            }
        }
        const scalar un = result.p.U & n;
        if (un > 0)
        {
            result.p.U -= un*n;
        }
    }
    return result;
}


Foam::scalar Foam::cohesiveHardSphereWallLaw::criticalSpeed
(
    const scalar m,
    const scalar r
) const
{
    return cohesiveHardSphereLaw::criticalSpeed(*cohesion_, e_, m, r);
}


// ************************************************************************* //
