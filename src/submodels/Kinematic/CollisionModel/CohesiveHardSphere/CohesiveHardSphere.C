/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CohesiveHardSphere.H"
#include "cellOccupancy.H"
#include "profiling.H"

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::checkCase() const
{
    const CloudType& cloud = this->owner();

    if (!cloud.solution().transient())
    {
        FatalErrorInFunction
            << "collisionModel cohesiveHardSphere of cloud " << cloud.name()
            << " needs a transient cloud (solution { transient yes; })"
            << nl << exit(FatalError);
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::updateRange
(
    const scalar rMax,
    const scalar UMax,
    const scalar dt
)
{
    range_.update(rMax, UMax, dt, walls_, *step_);
}


template<class CloudType>
Foam::stepCollisions::counts
Foam::CohesiveHardSphere<CloudType>::runStep(const scalar dt)
{
    stepCollisions& step = *step_;
    step.run
    (
        dt,
        this->owner().mesh().time().timeIndex(),
        spheres_.spheres,
        spheres_.keys,
        spheres_.images,
        deposits_.spheres(),
        deposits_.patches()
    );
    deposits_.take(step);

    for (stepOutcome& o : outcomes_)
    {
        o.clear();
    }

    const label nGiven = spheres_.xEnd.size();
    for (label i = 0; i < nGiven; ++i)
    {
        const label proci = spheres_.procOf[i];
        stepOutcome& o = outcomes_[proci];
        const label local = i - spheres_.offsets[proci];

        if (!step.alive(i))
        {
            o.removed.append(local);
            books_.merged(step.key(i));
        }
        else if (step.changed(i) || spheres_.pathChanged[i])
        {
            const stepCollisions::sphere s(step.final(i));
            o.moved.append(local);
            o.U.append(s.U);
            o.omega.append(s.omega);
            o.displacement.append(s.x - spheres_.xEnd[i]);
        }
    }

    // Each agglomerate goes in at its parent of the smallest key
    for (label k = nGiven; k < step.size(); ++k)
    {
        if (step.alive(k))
        {
            const stepCollisions::sphere s(step.final(k));
            const stepCollisions::image o(step.origin(k));
            const label proci = spheres_.procOf[o.index];
            stepOutcome& out = outcomes_[proci];
            out.agglomerates.append(s);
            out.parent.append(o.index - spheres_.offsets[proci]);
            out.toCentre.append(s.x - (spheres_.xEnd[o.index] + o.shift));
        }
    }

    step.recycle(spheres_.spheres, spheres_.keys);

    return step.stepCounts();
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::apply(const stepOutcome& o)
{
    addProfiling(apply, "cohesiveHardSphere::apply");

    CloudType& cloud = this->owner();

    forAll(o.moved, k)
    {
        parcelType& p = gather_.parcel(o.moved[k]);
        p.U() = o.U[k];
        p.angularMomentum() = p.momentOfInertia()*o.omega[k];
        mover_.add(p, o.displacement[k]);
    }

    DynamicList<parcelType*> agglomerates;
    forAll(o.agglomerates, k)
    {
        parcelType& p = injector_.inject
        (
            o.agglomerates[k],
            gather_.parcel(o.parent[k]),
            o.toCentre[k]
        );
        agglomerates.append(&p);
        books_.injected(labelPair(p.origProc(), p.origId()), p.mass());
    }

    // The occupancy, if the cloud keeps one, holds no removed parcel and
    // every new one (as after the cloud's own injection, moved parcels
    // keep their old cells until the cloud rebuilds it); parcels that
    // leave for another processor make a decomposed run rebuild it
    const bool occupied = cellOccupancyKept<CloudType>::kept(cloud);
    for (const label i : o.removed)
    {
        parcelType& p = gather_.parcel(i);
        if (occupied)
        {
            DynamicList<parcelType*>& cellParcels =
                cloud.cellOccupancy()[p.cell()];
            const label k = cellParcels.find(&p);
            cellParcels[k] = cellParcels.last();
            cellParcels.remove();
        }
        books_.removed(p.mass());
        injector_.remove(p);
    }

    const label stopped = mover_.move();
    if (stopped)
    {
        WarningInFunction
            << stopped << " particles met a boundary while moved to the new"
            << " ends of their paths, and stopped there" << endl;
    }

    if (Pstream::parRun())
    {
        rebuildCellOccupancy(cloud);
    }
    else if (occupied)
    {
        for (parcelType* pPtr : agglomerates)
        {
            cloud.cellOccupancy()[pPtr->cell()].append(pPtr);
        }
    }
}


// * * * * * * * * * * * * * * * * Phases * * * * * * * * * * * * * * * * * //

template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::gatherPhase(const scalar dt)
{
    addProfiling(gather, "cohesiveHardSphere::gather");

    gather_.undoInjectionMove(dt);
    CloudType& cloud = this->owner();
    walls_.updateVelocities(cloud.U(), wallLaws_.depositingPatches());

    // The first lists before the spheres are gathered: InteractionLists'
    // build holds octrees of every cell for a while (a bad diameter or a
    // non-finite velocity is left to the gather to report)
    if (!range_.valid())
    {
        scalar rMax = 0;
        scalar UMax = 0;
        for (const parcelType& p : cloud)
        {
            if (p.d() > 0 && p.d() < GREAT)
            {
                rMax = max(rMax, 0.5*p.d());
            }
            const scalar magU = mag(p.U());
            if (std::isfinite(magU))
            {
                UMax = max(UMax, magU);
            }
        }
        updateRange(rMax, UMax, dt);
    }

    // The books before the step, from the spheres gathered (each parcel is
    // one particle of the parcel's mass)
    const label nParcels = returnReduce(cloud.size(), sumOp<label>());
    gather_.gather
    (
        Pstream::master() ? nParcels : cloud.size(),
        spheres_,
        handOff_,
        debug > 1
    );
    books_.begin(nParcels, returnReduce(spheres_.mass, sumOp<scalar>()));
    trackingBooks_.check(nParcels, gather_.keysBefore());
    scene_.begin(nParcels, dt);
}


template<class CloudType>
bool Foam::CohesiveHardSphere<CloudType>::referPhase(const scalar dt)
{
    addProfiling(refer, "cohesiveHardSphere::refer");

    updateRange(spheres_.rMax, spheres_.UMax, dt);

    if (!range_.valid())
    {
        // No particle on any processor
        return false;
    }

    if (Pstream::parRun())
    {
        exchange_.referParticles(range_.lists(), spheres_);
        exchange_.gatherSpheres(books_.parcels(), spheres_, handOff_);
    }
    else
    {
        if (range_.lists().ril().size())
        {
            gather_.referImages(range_.lists(), spheres_);
        }
        spheres_.offsets = labelList({0, spheres_.spheres.size()});
    }
    return true;
}


template<class CloudType>
Foam::stepCollisions::counts
Foam::CohesiveHardSphere<CloudType>::eventsPhase(const scalar dt)
{
    addProfiling(events, "cohesiveHardSphere::events");

    // A decomposed run's events are the master's alone
    if (Pstream::master())
    {
        const label overlaps = initialOverlaps_.check(spheres_, dt);
        stepCollisions::counts counts(runStep(dt));
        counts.initialOverlaps = overlaps;
        return counts;
    }
    return stepCollisions::counts();
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::countersPhase
(
    stepCollisions::counts& counts,
    const scalar dt
)
{
    addProfiling(counters, "cohesiveHardSphere::counters");

    for
    (
        label* count
      : {&counts.collisions, &counts.bounces, &counts.agglomerations,
         &counts.repeats, &counts.wallCollisions, &counts.wallCaptures,
         &counts.wallRepeats, &counts.overlapping, &counts.capped,
         &counts.initialOverlaps, &counts.belowCritical}
    )
    {
        reduce(*count, sumOp<label>());
    }

    reduce(counts.approachSpeed, sumOp<scalar>());
    Pstream::mapCombineGather(counts.patchWallCollisions, plusEqOp<label>());
    Pstream::mapCombineScatter(counts.patchWallCollisions);

    deposits_.add(dt);
    reduce(counts.depositions, sumOp<label>());
    reduce(counts.depositCollisions, sumOp<label>());
    reduce(counts.depositedMass, sumOp<scalar>());

    books_.check
    (
        counts.agglomerations,
        counts.depositions,
        counts.depositedMass,
        gather_.keysBefore()
    );
    trackingBooks_.record();

    counters_.add(counts, deposits_);
    if (this->writeTime())
    {
        counters_.writeProperties(*this);
        if (wallLaws_.depositingPatches().size())
        {
            deposits_.writeProperties(*this);
        }
    }
    gather_.markParticleIds();

    const fileName sceneFile
    (
        Pstream::master() ? counters_.dir()/"scene" : fileName()
    );
    scene_.step(counts, books_.parcels(), dt, sceneFile);
    const Time& time = this->owner().db().time();
    const bool atEnd =
        time.value() > time.endTime().value() - 0.5*time.deltaTValue();
    if (this->writeTime() || atEnd)
    {
        scene_.write(sceneFile, atEnd);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::CohesiveHardSphere<CloudType>::CohesiveHardSphere
(
    const dictionary& dict,
    CloudType& owner
)
:
    CollisionModel<CloudType>(dict, owner, typeName),
    law_(this->coeffDict()),
    maxCollisions_(stepCollisions::maxCollisionsPerStep(this->coeffDict())),
    initialOverlaps_(this->coeffDict(), owner.name()),
    handOff_(dynamic_cast<wallInteraction*>(&owner.patchInteraction())),
    wallLaws_(*this, owner, handOff_ != nullptr),
    mover_(owner),
    injector_(owner, mover_),
    periods_(owner.mesh()),
    spheres_(),
    gather_(owner, mover_),
    walls_(owner.mesh(), wallLaws_.patchLaw(), spheres_),
    range_(owner, periods_),
    exchange_(owner, periods_),
    step_(),
    outcomes_(Pstream::nProcs()),
    deposits_(*this, owner),
    books_(owner),
    trackingBooks_(owner, handOff_, this->coeffDict()),
    counters_(*this, owner, wallLaws_, maxCollisions_),
    scene_(owner, law_, this->coeffDict(), maxCollisions_)
{
    checkCase();

    step_.reset
    (
        new stepCollisions
        (
            law_,
            walls_,
            wallLaws_.laws(),
            wallLaws_.roughnessSeed(),
            maxCollisions_
        )
    );

    // Before the cloud reads its parcels: a restart's counter, read with
    // the cloud's uniform properties, or zero
    gather_.markParticleIds();

    if (Pstream::parRun())
    {
        Info<< "    cohesiveHardSphere: decomposed in " << Pstream::nProcs()
            << ": the master collides the whole cloud, each processor tracks"
            << " its own" << endl;
    }

    if (Pstream::master() && wallLaws_.depositingPatches().size())
    {
        deposits_.listIn(counters_.dir());
    }

    if (debug > 1)
    {
        Info<< "cohesiveHardSphere: debug 2: every gathered position is"
            << " compared with particle::position()" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::collide()
{
    // The phases are OpenFOAM profiling's cohesiveHardSphere::<phase>
    const scalar dt = this->owner().solution().trackTime();

    gatherPhase(dt);

    stepCollisions::counts counts;
    if (referPhase(dt))
    {
        counts = eventsPhase(dt);
        if (Pstream::parRun())
        {
            exchange_.scatterOutcomes(outcomes_);
        }
        apply(outcomes_[Pstream::myProcNo()]);
    }

    countersPhase(counts, dt);
}


// ************************************************************************* //
