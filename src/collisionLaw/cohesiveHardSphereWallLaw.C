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

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::cohesiveHardSphereWallLaw::checkParticleMaterial
(
    const dictionary& pairCoeffs,
    const dictionary& material
)
{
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
    const dictionary& material
)
:
    e_(0),
    f_(0),
    tangentialCriterion_
    (
        coeffReaders::getChoice
        (
            pairCoeffs,
            "tangentialCriterion",
            cohesiveHardSphereLaw::tangentialCriterionNames
        )
    ),
    cohesion_()
{
    using namespace coeffReaders;

    checkKeys(wallCoeffs, keywords(true));

    e_ = getScalar(wallCoeffs, "e", closed(0, 1));
    f_ = getScalar(wallCoeffs, "f", atLeast(0));

    if (getSwitch(wallCoeffs, "deposition"))
    {
        FatalIOErrorInFunction(wallCoeffs)
            << "Bad value of keyword 'deposition' in dictionary "
            << wallCoeffs.name() << ": deposition = on is not implemented"
            << " yet (a captured particle fixed to the wall); deposition off"
            << " counts it and keeps it in flight" << nl
            << exit(FatalIOError);
    }

    const scalar roughness = getScalar(wallCoeffs, "roughness", closed(0, 90));
    if (roughness > 0)
    {
        FatalIOErrorInFunction(wallCoeffs)
            << "Bad value of keyword 'roughness' in dictionary "
            << wallCoeffs.name() << ": roughness = " << roughness
            << " is not implemented yet (the virtual rough wall); only"
            << " smooth walls, roughness 0" << nl
            << exit(FatalIOError);
    }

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

    const dictionary* patches = walls.findDict("patches", keyType::LITERAL);
    if (!patches)
    {
        return coeffs;
    }

    // Every override is checked, used here or not
    for (const entry& e : *patches)
    {
        if (e.isDict())
        {
            coeffReaders::checkKeys(e.dict(), keywords(false));
        }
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

Foam::vector Foam::cohesiveHardSphereWallLaw::Gct
(
    const sphere& p,
    const vector& n
)
{
    return p.U - (p.U & n)*n + p.r*(p.omega ^ n);
}


Foam::cohesiveHardSphereWallLaw::exchange
Foam::cohesiveHardSphereWallLaw::impulse
(
    const sphere& p,
    const vector& n
) const
{
    // The wall: infinite mass and radius, at rest
    return cohesiveHardSphereLaw::impulse
    (
        p.m,
        p.r,
        n,
        p.U,
        Gct(p, n),
        e_,
        f_,
        *cohesion_
    );
}


void Foam::cohesiveHardSphereWallLaw::apply
(
    const exchange& ex,
    const vector& n,
    sphere& p
)
{
    const vector J((ex.Jna + ex.Jnc)*n + ex.Jt*ex.t);

    p.U += J/p.m;
    p.omega += p.r*(n ^ J)/p.I();
}


Foam::cohesiveHardSphereWallLaw::outcome
Foam::cohesiveHardSphereWallLaw::collide
(
    const sphere& p,
    const vector& n
) const
{
    outcome result;
    result.captured = false;
    result.sliding = false;
    result.Jna = 0;
    result.Jnc = 0;
    result.Jt = 0;
    result.tc = 0;
    result.repeats = 0;
    result.p = p;

    for (label exchangei = 0; ; ++exchangei)
    {
        const exchange ex(impulse(result.p, n));

        if (exchangei == 0)
        {
            result.sliding = ex.sliding;
        }
        result.Jna += ex.Jna;
        result.Jnc += ex.Jnc;
        result.Jt += ex.Jt;
        result.tc += ex.tc;

        apply(ex, n, result.p);

        if
        (
            cohesiveHardSphereLaw::captures(ex, tangentialCriterion_)
         || exchangei == cohesiveHardSphereLaw::maxRepeats
        )
        {
            // Held by the wall but not fixed to it: it keeps moving along
            // the wall, no longer into it
            result.captured = true;
            const scalar un = result.p.U & n;
            if (un > 0)
            {
                result.p.U -= un*n;
            }
            return result;
        }

        // Eq. 20 held: the particle leaves still approaching and collides
        // again at once, as a pair does
        if (!ex.normalCaptured)
        {
            return result;
        }
        ++result.repeats;
    }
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
