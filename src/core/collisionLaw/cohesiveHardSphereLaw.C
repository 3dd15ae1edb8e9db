/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cohesiveHardSphereLaw.H"
#include "coeffReaders.H"
#include "tensor.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::cohesiveHardSphereLaw::tangentialCriterionType>
Foam::cohesiveHardSphereLaw::tangentialCriterionNames
({
    {tangentialCriterionType::paper, "paper"},
    {tangentialCriterionType::none, "none"},
});


const Foam::Enum<Foam::cohesiveHardSphereLaw::agglomerateInertiaType>
Foam::cohesiveHardSphereLaw::agglomerateInertiaNames
({
    {agglomerateInertiaType::paper, "paper"},
    {agglomerateInertiaType::tensor, "tensor"},
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cohesiveHardSphereLaw::cohesiveHardSphereLaw(const dictionary& coeffs)
:
    e_(coeffReaders::getScalar(coeffs, "e", coeffReaders::closed(0, 1))),
    f_(coeffReaders::getScalar(coeffs, "f", coeffReaders::atLeast(0))),
    tangentialCriterion_
    (
        coeffReaders::getChoice
        (
            coeffs,
            "tangentialCriterion",
            tangentialCriterionNames
        )
    ),
    agglomerateInertia_
    (
        coeffReaders::getChoice
        (
            coeffs,
            "agglomerateInertia",
            agglomerateInertiaNames
        )
    ),
    agglomeration_(coeffReaders::getSwitch(coeffs, "agglomeration")),
    cohesion_(cohesionModel::New(coeffs))
{
    // Every law's Coeffs may stand by, only the selected one's is read;
    // walls is the wall law's (cohesiveHardSphereWallLaw), initialOverlaps,
    // onInvalidScene, trackingBooks and maxCollisionsPerStep the cloud's
    // (CohesiveHardSphere),
    // the last three the collisions.dat writer's (functionObjects::writeFile)
    wordList allowed
    ({
        "e", "f", "tangentialCriterion", "agglomerateInertia",
        "agglomeration", "cohesion", "walls", "initialOverlaps",
        "onInvalidScene", "trackingBooks", "maxCollisionsPerStep",
        "writePrecision", "writeToFile",
        "useUserTime"
    });
    for (const word& law : cohesionModel::lawNames())
    {
        allowed.append(law + "Coeffs");
    }
    coeffReaders::checkKeys(coeffs, allowed);

    const entry* walls = coeffs.findEntry("walls", keyType::LITERAL);
    if (walls && !walls->isDict())
    {
        FatalIOErrorInFunction(coeffs)
            << "Bad value of keyword 'walls' in dictionary " << coeffs.name()
            << ": walls must be a dictionary, the wall law's" << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cohesiveHardSphereLaw::mEff
(
    const sphere& p1,
    const sphere& p2
)
{
    return p1.m*p2.m/(p1.m + p2.m);
}


Foam::scalar Foam::cohesiveHardSphereLaw::rEff
(
    const sphere& p1,
    const sphere& p2
)
{
    return p1.r*p2.r/(p1.r + p2.r);
}


Foam::vector Foam::cohesiveHardSphereLaw::normal
(
    const sphere& p1,
    const sphere& p2
)
{
    const vector d(p2.x - p1.x);
    return d/mag(d);
}


Foam::vector Foam::cohesiveHardSphereLaw::Gct
(
    const sphere& p1,
    const sphere& p2,
    const vector& n
)
{
    const vector G(p1.U - p2.U);
    return G - (G & n)*n + p1.r*(p1.omega ^ n) + p2.r*(p2.omega ^ n);
}


Foam::cohesiveHardSphereLaw::exchange Foam::cohesiveHardSphereLaw::impulse
(
    const scalar mEff,
    const scalar rEff,
    const vector& n,
    const vector& G0,
    const vector& Gct0,
    const scalar e,
    const scalar f,
    const cohesionModel& cohesion
)
{
    const scalar m = mEff;
    const scalar nG0 = n & G0;

    exchange ex;

    ex.Jna = -m*(1 + e)*nG0;

    const cohesionModel::impulse cohesive = cohesion.Jnc(m, rEff, nG0);
    ex.Jnc = cohesive.Jnc;
    ex.tc = cohesive.tc;

    const scalar magGct0 = mag(Gct0);
    ex.t = magGct0 > 0 ? Gct0/magGct0 : Zero;

    // Cohesion presses the surfaces together: it adds to the friction load
    const scalar load =
        cohesive.frictionLoad == cohesionModel::hardSphereLoad
      ? mag(ex.Jna) + ex.Jnc
      : cohesive.frictionLoad;
    const scalar JtSlide = -f*load;
    const scalar JtStick = -(2.0/7.0)*m*magGct0;

    // Eq. 9; without slip, or at exact equality, the pair sticks
    ex.sliding = JtSlide > JtStick;
    ex.Jt = ex.sliding ? JtSlide : JtStick;

    ex.normalCaptured = ex.Jnc > m*e*nG0;

    // Both sides negative: friction must stop the relative translation
    const scalar Jtl = -m*(ex.t & G0);
    ex.tangentialCaptured = ex.Jt < Jtl;

    return ex;
}


bool Foam::cohesiveHardSphereLaw::captures
(
    const exchange& ex,
    const tangentialCriterionType tangentialCriterion
)
{
    if (!ex.normalCaptured)
    {
        return false;
    }

    // Eq. 21 concerns sliding only: a sticking pair has no slip left
    return
        !ex.sliding
     || tangentialCriterion == tangentialCriterionType::none
     || ex.tangentialCaptured;
}


Foam::cohesiveHardSphereLaw::exchange Foam::cohesiveHardSphereLaw::impulse
(
    const sphere& p1,
    const sphere& p2,
    const vector& n
) const
{
    return impulse
    (
        mEff(p1, p2),
        rEff(p1, p2),
        n,
        p1.U - p2.U,
        Gct(p1, p2, n),
        e_,
        f_,
        *cohesion_
    );
}


bool Foam::cohesiveHardSphereLaw::agglomerates(const exchange& ex) const
{
    return agglomeration_ && captures(ex, tangentialCriterion_);
}


void Foam::cohesiveHardSphereLaw::apply
(
    const exchange& ex,
    const vector& n,
    sphere& p1,
    sphere& p2
)
{
    const vector J((ex.Jna + ex.Jnc)*n + ex.Jt*ex.t);

    p1.U += J/p1.m;
    p2.U -= J/p2.m;

    // -J acts on 2 at -r2 n: the same torque sense as J on 1 at r1 n
    p1.omega += p1.r*(n ^ J)/p1.I();
    p2.omega += p2.r*(n ^ J)/p2.I();
}


Foam::cohesiveHardSphereLaw::sphere Foam::cohesiveHardSphereLaw::agglomerate
(
    const sphere& p1,
    const sphere& p2
) const
{
    const scalar M = p1.m + p2.m;

    sphere agg;
    agg.m = M;
    agg.r = cbrt(pow3(p1.r) + pow3(p2.r));

    // Eq. 24 (x1 + a1 n at contact), exact also slightly off contact
    agg.x = (p1.m*p1.x + p2.m*p2.x)/M;

    // Eq. 22
    agg.U = (p1.m*p1.U + p2.m*p2.U)/M;

    // Eq. 27: angular momentum about the centre of mass
    const vector L
    (
        ((p1.x - agg.x) ^ (p1.m*p1.U)) + p1.I()*p1.omega
      + ((p2.x - agg.x) ^ (p2.m*p2.U)) + p2.I()*p2.omega
    );

    // Eq. 26: the dumbbell's inertia across the tie-line
    const scalar Iacross =
        p1.I() + p2.I() + mEff(p1, p2)*sqr(p1.r + p2.r);

    if (agglomerateInertia_ == agglomerateInertiaType::paper)
    {
        // Eq. 23
        agg.omega = L/Iacross;
    }
    else
    {
        // Along the tie-line only the spheres' own inertia counts
        const vector n(normal(p1, p2));
        const scalar Ialong = p1.I() + p2.I();
        const scalar Ln = n & L;
        agg.omega = (Ln/Ialong)*n + (L - Ln*n)/Iacross;
    }

    return agg;
}


Foam::cohesiveHardSphereLaw::outcome Foam::cohesiveHardSphereLaw::collide
(
    const sphere& p1,
    const sphere& p2
) const
{
    const vector n(normal(p1, p2));

    outcome result;
    result.p1 = p1;
    result.p2 = p2;

    for (label exchangei = 0; ; ++exchangei)
    {
        const exchange ex(impulse(result.p1, result.p2, n));

        if (exchangei == 0)
        {
            result.sliding = ex.sliding;
            result.belowCritical = ex.normalCaptured;
        }
        result.add(ex);

        if (agglomerates(ex) || exchangei == maxRepeats)
        {
            result.agglomerated = true;
            result.agglomerate = agglomerate(result.p1, result.p2);
            return result;
        }

        apply(ex, n, result.p1, result.p2);

        // Eq. 20 held, so n.G = -e n.G0 + Jn,c/m* > 0: the pair is still in
        // contact and approaching, and collides again at once. (Decided by
        // Eq. 20 rather than by the sign of the rounded n.G, which e = 0
        // would leave at +-1e-18.)
        if (!agglomeration_ || !ex.normalCaptured)
        {
            return result;
        }
        ++result.repeats;
    }
}


Foam::cohesiveHardSphereLaw::immovableOutcome
Foam::cohesiveHardSphereLaw::collideImmovable
(
    const sphere& p,
    const vector& n,
    const scalar rEff,
    const scalar e,
    const scalar f,
    const cohesionModel& cohesion,
    const tangentialCriterionType tangentialCriterion
)
{
    immovableOutcome result;
    result.p = p;

    for (label exchangei = 0; ; ++exchangei)
    {
        // The body: infinite mass, at rest, without spin
        sphere& s = result.p;
        const vector Gct0(s.U - (s.U & n)*n + s.r*(s.omega ^ n));
        const exchange ex(impulse(s.m, rEff, n, s.U, Gct0, e, f, cohesion));

        if (exchangei == 0)
        {
            result.sliding = ex.sliding;
        }
        result.add(ex);

        const vector J((ex.Jna + ex.Jnc)*n + ex.Jt*ex.t);
        s.U += J/s.m;
        s.omega += s.r*(n ^ J)/s.I();

        if (captures(ex, tangentialCriterion) || exchangei == maxRepeats)
        {
            result.captured = true;
            return result;
        }

        // Eq. 20 held: the sphere leaves still approaching and collides
        // again at once, as a pair does
        if (!ex.normalCaptured)
        {
            return result;
        }
        ++result.repeats;
    }
}


Foam::cohesiveHardSphereLaw::immovableOutcome
Foam::cohesiveHardSphereLaw::collideFixed
(
    const sphere& p1,
    const sphere& p2
) const
{
    return collideImmovable
    (
        p1,
        normal(p1, p2),
        rEff(p1, p2),
        e_,
        f_,
        *cohesion_,
        tangentialCriterion_
    );
}


Foam::scalar Foam::cohesiveHardSphereLaw::criticalSpeed
(
    const scalar mEff,
    const scalar rEff
) const
{
    return criticalSpeed(*cohesion_, e_, mEff, rEff);
}


Foam::scalar Foam::cohesiveHardSphereLaw::criticalSpeed
(
    const cohesionModel& cohesion,
    const scalar e,
    const scalar mEff,
    const scalar rEff
)
{
    // Eq. 20 captures while Jn,c > m* e n.G0: bisect on log n.G0
    auto captured = [&](const scalar nG0)
    {
        return cohesion.Jnc(mEff, rEff, nG0).Jnc > mEff*e*nG0;
    };

    scalar lo = 1e-12;
    scalar hi = 1e6;
    if (!captured(lo))
    {
        return 0;
    }
    if (captured(hi))
    {
        return hi;
    }
    for (label i = 0; i < 200 && hi > (1 + 1e-12)*lo; ++i)
    {
        const scalar mid = sqrt(lo*hi);
        (captured(mid) ? lo : hi) = mid;
    }
    return sqrt(lo*hi);
}


// ************************************************************************* //
