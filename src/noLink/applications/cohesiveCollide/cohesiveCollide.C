/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    cohesiveCollide

Group
    grpLagrangianUtilities

Description
    Single-collision calculator of the cohesive hard-sphere law: collides
    each listed pair of spheres once and writes the outcome as one JSON
    object per pair, one per line, to standard output (the law's log lines
    never start with '{').

    Input, an OpenFOAM dictionary file:
    \verbatim
    cohesiveHardSphereCoeffs { e 0.9; f 0.15; ... }   // as in a cloud
    pairs
    (
        {
            d1 15e-6; d2 10e-6;                 // diameters [m]
            rho1 2200; rho2 2200;               // densities [kg/m3]
            x1 (0 0 0); x2 (8.84e-6 8.84e-6 0); // centres at contact [m]
            U1 (0.07 0 0); U2 (-0.035 0 0);     // velocities [m/s]
            omega1 (0 0 0); omega2 (0 0 0);     // angular velocities [rad/s]
        }
    );
    \endverbatim

    Output keys: outcome (bounce | agglomerate), regime (slide | stick, of
    the first exchange), Jna, Jnc, Jt, tc (summed over the exchanges of the
    collision, repeats included), repeats; after a bounce U1, U2, omega1,
    omega2; for an agglomerate d, x, U, omega. SI units, 17 significant
    digits.

    Particle-wall collisions by the wall law (cohesiveHardSphereCoeffs'
    walls dictionary; the particles' material as the cloud's
    constantProperties gives it), each listed hit once:
    \verbatim
    constantProperties { youngsModulus 7e10; poissonsRatio 0.16; }
    wallHits
    (
        {
            d 10e-6; rho 2200;                  // [m], [kg/m3]
            U (0 -0.03 0); omega (0 0 0);       // [m/s], [rad/s]
            n (0 -1 0);                         // the wall's outward normal
            patch lowerWall;                    // optional: its overrides
        }
    );
    \endverbatim
    Output keys: outcome (bounce | captured), regime, Jna, Jnc, Jt, tc,
    repeats, U, omega, nWall (the normal of the first exchange: the
    virtual wall's on a rough wall, whose tilts the walls' seed draws, one
    stream over the hits in order).

\*---------------------------------------------------------------------------*/

#include "cohesiveHardSphereWallLaw.H"
#include "mathematicalConstants.H"
#include "applicationIO.H"
#include "coeffReaders.H"

#include <iostream>

using namespace Foam;
using namespace Foam::applicationIO;
using namespace Foam::coeffReaders;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- One sphere of one pair, from the keys ending in suffix ("1" or "2")
cohesiveHardSphereLaw::sphere readSphere
(
    const dictionary& pairDict,
    const word& suffix
)
{
    coeffReaders::checkKeys
    (
        pairDict,
        {"d1", "d2", "rho1", "rho2", "x1", "x2", "U1", "U2", "omega1", "omega2"}
    );
    const scalar d = getScalar(pairDict, "d" + suffix, above(0));
    const scalar rho = getScalar(pairDict, "rho" + suffix, above(0));

    cohesiveHardSphereLaw::sphere p;
    p.r = d/2;
    p.m = rho*constant::mathematical::pi*pow3(d)/6;
    p.x = pairDict.get<vector>("x" + suffix, keyType::LITERAL);
    p.U = pairDict.get<vector>("U" + suffix, keyType::LITERAL);
    p.omega = pairDict.get<vector>("omega" + suffix, keyType::LITERAL);
    return p;
}

//- One wall hit's particle and the wall's outward unit normal
cohesiveHardSphereLaw::sphere readWallHit
(
    const dictionary& hitDict,
    const label hiti,
    vector& n
)
{
    coeffReaders::checkKeys(hitDict, {"d", "rho", "U", "omega", "n", "patch"});
    const scalar d = getScalar(hitDict, "d", above(0));
    const scalar rho = getScalar(hitDict, "rho", above(0));

    cohesiveHardSphereLaw::sphere p;
    p.r = d/2;
    p.m = rho*constant::mathematical::pi*pow3(d)/6;
    p.x = Zero;
    p.U = hitDict.get<vector>("U", keyType::LITERAL);
    p.omega = hitDict.get<vector>("omega", keyType::LITERAL);

    n = hitDict.get<vector>("n", keyType::LITERAL);
    if (!(mag(n) > 0))
    {
        FatalIOErrorInFunction(hitDict)
            << "wallHits[" << hiti << "]: n = " << n << " must not be zero"
            << nl << exit(FatalIOError);
    }
    n /= mag(n);
    if (!((n & p.U) > 0))
    {
        FatalIOErrorInFunction(hitDict)
            << "wallHits[" << hiti << "]: the particle does not approach the"
            << " wall: n.U = " << (n & p.U) << " m/s must be > 0" << nl
            << exit(FatalIOError);
    }
    return p;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Collide pairs of spheres once by the cohesive hard-sphere law of"
        " Kosinski & Hoffmann (2010) and write one JSON object per pair to"
        " standard output, a line each (the law's log lines never start"
        " with '{').\n"
        "The dictionary file holds a cohesiveHardSphereCoeffs sub-dictionary,"
        " exactly as in constant/kinematicCloudProperties, and a list 'pairs'"
        " of entries { d1; d2; rho1; rho2; x1; x2; U1; U2; omega1; omega2; }"
        " in SI units, x1 and x2 at contact (|x2 - x1| = (d1 + d2)/2 within"
        " 1e-6 relative) and approaching (n.(U1 - U2) > 0 with n from 1 to 2).\n"
        "Output keys: outcome (bounce|agglomerate), regime (slide|stick, of"
        " the first exchange), Jna, Jnc, Jt [N s] and tc [s] (summed over the"
        " exchanges of the collision), repeats (immediate re-collisions of"
        " the paper reading of Eq. 21); after a bounce U1, U2, omega1, omega2;"
        " for an agglomerate d, x, U, omega.\n"
        "With a walls sub-dictionary, the particles' material in"
        " constantProperties { youngsModulus; poissonsRatio; } and a list"
        " 'wallHits' of entries { d; rho; U; omega; n; } (n the wall's outward"
        " normal, n.U > 0; optionally patch, for its overrides), each hit is"
        " collided once by the wall law: outcome (bounce|captured), regime,"
        " Jna, Jnc, Jt, tc, repeats, U, omega, nWall (the first exchange's"
        " normal: a rough wall's virtual one, drawn from the walls' seed)."
    );
    argList::addArgument("dictFile", "The dictionary file of coefficients and pairs");
    applicationIO::noCase();

    argList args(argc, argv);
    const dictionary dict(applicationIO::readDictFile(args));

    // A misspelt list would otherwise collide nothing, silently
    coeffReaders::checkKeys
    (
        dict,
        {"FoamFile", "cohesiveHardSphereCoeffs", "constantProperties", "pairs",
         "wallHits"}
    );
    const dictionary& coeffs = dict.subDict("cohesiveHardSphereCoeffs");
    const cohesiveHardSphereLaw law(coeffs);

    const List<dictionary> pairs
    (
        dict.getOrDefault<List<dictionary>>("pairs", List<dictionary>())
    );

    forAll(pairs, pairi)
    {
        dictionary pairDict(pairs[pairi]);
        pairDict.name() = dict.name() + "/pairs/" + Foam::name(pairi);

        const cohesiveHardSphereLaw::sphere p1(readSphere(pairDict, "1"));
        const cohesiveHardSphereLaw::sphere p2(readSphere(pairDict, "2"));

        const scalar distance = mag(p2.x - p1.x);
        const scalar contact = p1.r + p2.r;
        if (!(mag(distance - contact) <= 1e-6*contact))
        {
            FatalIOErrorInFunction(pairDict)
                << "pairs[" << pairi << "]: the spheres are not in contact: "
                << "|x2 - x1| = " << distance << " but (d1 + d2)/2 = "
                << contact << " (tolerance 1e-6 relative)" << nl
                << exit(FatalIOError);
        }

        const scalar nG0 =
            cohesiveHardSphereLaw::normal(p1, p2) & (p1.U - p2.U);
        if (!(nG0 > 0))
        {
            FatalIOErrorInFunction(pairDict)
                << "pairs[" << pairi << "]: the spheres are not approaching:"
                << " n.(U1 - U2) = " << nG0 << " m/s must be > 0" << nl
                << exit(FatalIOError);
        }

        const cohesiveHardSphereLaw::outcome result(law.collide(p1, p2));

        std::cout
            << "{\"outcome\": "
            << quoted(result.agglomerated ? "agglomerate" : "bounce")
            << ", \"regime\": " << quoted(result.sliding ? "slide" : "stick")
            << ", \"Jna\": " << number(result.Jna)
            << ", \"Jnc\": " << number(result.Jnc)
            << ", \"Jt\": " << number(result.Jt)
            << ", \"tc\": " << number(result.tc)
            << ", \"repeats\": " << result.repeats;

        if (result.agglomerated)
        {
            const cohesiveHardSphereLaw::sphere& agg = result.agglomerate;
            std::cout
                << ", \"d\": " << number(2*agg.r)
                << ", \"x\": " << array(agg.x)
                << ", \"U\": " << array(agg.U)
                << ", \"omega\": " << array(agg.omega);
        }
        else
        {
            std::cout
                << ", \"U1\": " << array(result.p1.U)
                << ", \"U2\": " << array(result.p2.U)
                << ", \"omega1\": " << array(result.p1.omega)
                << ", \"omega2\": " << array(result.p2.omega);
        }
        std::cout << "}" << std::endl;
    }

    const List<dictionary> hits
    (
        dict.getOrDefault<List<dictionary>>("wallHits", List<dictionary>())
    );
    if (hits.size() && !coeffs.found("walls", keyType::LITERAL))
    {
        FatalIOErrorInFunction(coeffs)
            << "wallHits need a walls dictionary in " << coeffs.name() << nl
            << exit(FatalIOError);
    }
    if (hits.size() && !dict.isDict("constantProperties"))
    {
        FatalIOErrorInFunction(dict)
            << "wallHits need a constantProperties dictionary (the particles'"
            << " youngsModulus and poissonsRatio) in " << dict.name() << nl
            << exit(FatalIOError);
    }

    // One stream for the rough walls of all hits, in their order
    autoPtr<normalDeviates> deviates;
    if (hits.size())
    {
        const dictionary& walls = coeffs.subDict("walls");
        if (walls.found("seed", keyType::LITERAL))
        {
            deviates.reset
            (
                new normalDeviates(walls.get<label>("seed", keyType::LITERAL))
            );
        }
    }

    forAll(hits, hiti)
    {
        dictionary hitDict(hits[hiti]);
        hitDict.name() = dict.name() + "/wallHits/" + Foam::name(hiti);

        const cohesiveHardSphereWallLaw wallLaw
        (
            cohesiveHardSphereWallLaw::coeffsFor
            (
                coeffs.subDict("walls"),
                hitDict.getOrDefault<word>("patch", word::null),
                wordList()
            ),
            coeffs,
            dict.subDict("constantProperties")
        );

        if (wallLaw.roughness() > 0 && !deviates.valid())
        {
            FatalIOErrorInFunction(coeffs.subDict("walls"))
                << "A rough wall (roughness > 0) needs the keyword 'seed' in "
                << coeffs.subDict("walls").name() << nl
                << exit(FatalIOError);
        }

        vector n;
        const cohesiveHardSphereLaw::sphere p(readWallHit(hitDict, hiti, n));
        const cohesiveHardSphereWallLaw::outcome result
        (
            wallLaw.collide(p, n, deviates.get())
        );

        std::cout
            << "{\"outcome\": "
            << quoted(result.captured ? "captured" : "bounce")
            << ", \"regime\": " << quoted(result.sliding ? "slide" : "stick")
            << ", \"Jna\": " << number(result.Jna)
            << ", \"Jnc\": " << number(result.Jnc)
            << ", \"Jt\": " << number(result.Jt)
            << ", \"tc\": " << number(result.tc)
            << ", \"repeats\": " << result.repeats
            << ", \"U\": " << array(result.p.U)
            << ", \"omega\": " << array(result.p.omega)
            << ", \"nWall\": " << array(result.nWall)
            << "}" << std::endl;
    }

    return 0;
}


// ************************************************************************* //
