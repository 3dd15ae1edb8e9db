/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "stepCollisions.H"
#include "coeffReaders.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::label Foam::stepCollisions::defaultMaxCollisionsPerStep = 1000;


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::label Foam::stepCollisions::maxCollisionsPerStep
(
    const dictionary& coeffs
)
{
    return coeffReaders::getCountOrDefault
    (
        coeffs,
        "maxCollisionsPerStep",
        defaultMaxCollisionsPerStep,
        coeffReaders::closed(1, 1e6)
    );
}

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::stepCollisions::stepCollisions
(
    const cohesiveHardSphereLaw& law,
    const wallSource& source,
    const PtrList<cohesiveHardSphereWallLaw>& wallLaws,
    const label roughnessSeed,
    const label maxCollisions
)
:
    stepPaths(source),
    law_(law),
    wallLaws_(wallLaws),
    roughnessSeed_(roughnessSeed),
    maxCollisions_(maxCollisions),
    stepIndex_(0),
    log_(nullptr)
{}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::stepCollisions::deposit
(
    const label a,
    const scalar t,
    const label patch
)
{
    ++counts_.depositions;
    counts_.depositedMass += spheres_[a].m;
    fix(a, t, patch);
}


bool Foam::stepCollisions::capped(const label a)
{
    if (nCollided_[a] >= maxCollisions_)
    {
        ++counts_.capped;
        return true;
    }
    return false;
}


void Foam::stepCollisions::collidePair(const event& ev)
{
    const label a = ev.a;
    const label b = ev.b;
    const scalar t = ev.time;

    if
    (
        nCollided_[a] >= maxCollisions_
     || nCollided_[b] >= maxCollisions_
    )
    {
        ++counts_.capped;
        return;
    }

    sphere p1(spheres_[a]);
    p1.x = positionAt(a, t);
    sphere p2(spheres_[b]);
    p2.x = positionAt(b, t) + ev.shift;

    if (mag(p2.x - p1.x) < (1 - 1e-9)*(p1.r + p2.r))
    {
        ++counts_.overlapping;
    }

    const cohesiveHardSphereLaw::outcome result(law_.collide(p1, p2));

    ++counts_.collisions;
    if (log_)
    {
        log_->events.append(eventRecord{t, a, b, -1, result.agglomerated});
    }
    counts_.approachSpeed +=
        max((p1.U - p2.U) & cohesiveHardSphereLaw::normal(p1, p2), scalar(0));
    counts_.repeats += result.repeats;
    if (result.belowCritical)
    {
        ++counts_.belowCritical;
    }

    if (result.agglomerated)
    {
        ++counts_.agglomerations;

        agglomerate(a, b, ev.shift, t, result.agglomerate);
        return;
    }

    ++counts_.bounces;

    sphere& s1 = spheres_[a];
    s1.x = p1.x;
    s1.U = result.p1.U;
    s1.omega = result.p1.omega;

    sphere& s2 = spheres_[b];
    s2.x = p2.x - ev.shift;
    s2.U = result.p2.U;
    s2.omega = result.p2.omega;

    for (const label i : {a, b})
    {
        tLast_[i] = t;
        ++version_[i];
        ++nCollided_[i];
        lastTime_[i] = t;
    }
    lastPartner_[a] = b;
    lastPartner_[b] = a;

    queueAll(a, t);
    queueAll(b, t);
}


void Foam::stepCollisions::collideWall(const event& ev)
{
    const label a = ev.a;
    const scalar t = ev.time;

    if (capped(a))
    {
        return;
    }

    const wallFace& wf = source_.walls()[ev.wall];
    const vector& n = wf.normal;
    ++counts_.wallCollisions;
    ++counts_.patchWallCollisions(wf.patch);
    if (log_)
    {
        log_->events.append(eventRecord{t, a, -1, ev.wall, false});
    }

    if (wf.law < 0)
    {
        // Smooth wall, restitution 1: the normal velocity reverses, the
        // spin stays
        sphere& s = spheres_[a];
        s.x = positionAt(a, t);
        s.U -= 2*(s.U & n)*n;
    }
    else
    {
        // The law in the frame of the wall's surface, which slides along
        // its plane (a smooth wall reflects alike in every such frame)
        const cohesiveHardSphereWallLaw& law = wallLaws_[wf.law];
        sphere p(spheres_[a]);
        p.x = positionAt(a, t);
        // The wall's surface where the sphere touches its plane
        const vector Uw
        (
            source_.wallVelocity(ev.wall, p.x - ((p.x - wf.centre) & n)*n)
        );
        p.U -= Uw;
        // A rough wall's tilts follow from this collision alone
        normalDeviates deviates
        (
            roughnessSeed_, key_[a], stepIndex_, nCollided_[a]
        );
        cohesiveHardSphereWallLaw::outcome result
        (
            law.collide(p, n, &deviates)
        );
        result.p.U += Uw;
        counts_.wallRepeats += result.repeats;
        if (result.captured)
        {
            ++counts_.wallCaptures;
            if (law.deposition())
            {
                deposit(a, t, wf.patch);
                return;
            }
        }
        sphere& s = spheres_[a];
        s.x = p.x;
        s.U = result.p.U;
        s.omega = result.p.omega;
        lastWall_[a] = ev.wall;
        lastWallTime_[a] = t;
    }
    setOff(a, t);
}


void Foam::stepCollisions::collideFixed(const event& ev)
{
    const label a = ev.a;
    const scalar t = ev.time;

    if (capped(a))
    {
        return;
    }

    sphere p1(spheres_[a]);
    p1.x = positionAt(a, t);
    sphere p2(fixed_[ev.fixed]);
    p2.x += ev.shift;

    const cohesiveHardSphereLaw::immovableOutcome result
    (
        law_.collideFixed(p1, p2)
    );
    ++counts_.depositCollisions;
    counts_.repeats += result.repeats;

    if (result.captured)
    {
        deposit(a, t, fixedPatch_[ev.fixed]);
        return;
    }

    sphere& s = spheres_[a];
    s.x = p1.x;
    s.U = result.p.U;
    s.omega = result.p.omega;
    setOff(a, t);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::stepCollisions::run
(
    const scalar deltaT,
    const label stepIndex,
    DynamicList<sphere>& start,
    DynamicList<labelPair>& keys,
    const UList<image>& images,
    const UList<sphere>& deposits,
    const labelUList& depositPatches
)
{
    counts_ = counts();
    stepIndex_ = stepIndex;
    if (log_)
    {
        log_->events.clear();
        log_->candidates.clear();
    }
    stepPaths::start
    (
        deltaT,
        start,
        keys,
        images,
        deposits,
        depositPatches,
        log_ ? &log_->candidates : nullptr
    );

    while (!queue_.empty())
    {
        const event ev(queue_.top());
        queue_.pop();

        if (!current(ev))
        {
            continue;
        }

        if (ev.fixed >= 0)
        {
            collideFixed(ev);
        }
        else if (ev.b < 0)
        {
            collideWall(ev);
        }
        else
        {
            collidePair(ev);
        }
    }
}


// ************************************************************************* //
