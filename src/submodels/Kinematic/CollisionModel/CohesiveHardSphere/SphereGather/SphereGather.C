/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "SphereGather.H"
#include "cellOccupancy.H"
#include "compensatedSum.H"
#include "clearWithRoom.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::SphereGather<CloudType>::checkParcel(const parcelType& p) const
{
    if (mag(p.nParticle() - 1) > 1e-9)
    {
        FatalErrorInFunction
            << "collisionModel cohesiveHardSphere of cloud "
            << cloud_.name() << ": a parcel at " << p.position()
            << " carries nParticle = " << p.nParticle() << " particles."
            << " Every parcel must be one particle: inject with"
            << " parcelBasisType fixed and nParticle 1." << nl
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::SphereGather<CloudType>::SphereGather
(
    CloudType& cloud,
    ParcelMover<CloudType>& mover
)
:
    cloud_(cloud),
    mover_(mover),
    positions_(cloud.mesh()),
    parcels_(),
    keysBefore_(),
    idMark_(Pstream::nProcs(), 0),
    cellStart_(),
    cellOrder_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SphereGather<CloudType>::markParticleIds()
{
    idMark_ = 0;
    idMark_[Pstream::myProcNo()] = particle::particleCount_;
    Pstream::gatherList(idMark_);
    Pstream::scatterList(idMark_);
}


template<class CloudType>
void Foam::SphereGather<CloudType>::undoInjectionMove(const scalar dt)
{
    // v1912's injection moves a new parcel from the injection point over
    // the rest of the step (dt_inj, counted in its age), and the cloud's
    // motion then moves it the whole step again (age dt_inj + dt). New:
    // an origId beyond its processor's counter at the previous step. Also
    // moved by the injection: older than dt, which tells injected parcels
    // from those a case's first step reads (age 0 in the file; their ids
    // may start at the counter when the case has no uniform properties).
    // A parcel from a processor this run does not have (a restart on fewer)
    // was not injected in it. No processor made a parcel: nothing to look
    // for (most steps).
    if
    (
        !returnReduce
        (
            particle::particleCount_ != idMark_[Pstream::myProcNo()],
            orOp<bool>()
        )
    )
    {
        return;
    }

    bool moved = false;
    for (parcelType& p : cloud_)
    {
        if
        (
            p.origProc() < idMark_.size()
         && p.origId() >= idMark_[p.origProc()]
         && p.age() > dt*(1 + 1e-9)
        )
        {
            mover_.add(p, -p.U()*dt);
            p.age() -= dt;
            moved = true;
        }
    }

    if (returnReduce(moved, orOp<bool>()))
    {
        const label stopped = mover_.move();
        if (stopped)
        {
            WarningInFunction
                << stopped << " injected particles met a boundary while moved"
                << " back by the step the cloud moved them after their"
                << " injection, and stopped there" << endl;
        }
        // The collisions' removals look parcels up in their cells, and a
        // decomposed run refers particles by them
        if (Pstream::parRun() || cellOccupancyKept<CloudType>::kept(cloud_))
        {
            rebuildCellOccupancy(cloud_);
        }
    }
}


template<class CloudType>
void Foam::SphereGather<CloudType>::gather
(
    const label nSpheres,
    stepSpheres& spheres,
    wallInteraction* handOff,
    const bool checkPositions
)
{
    const scalar dt = cloud_.solution().trackTime();
    const label proci = Pstream::myProcNo();

    clearWithRoom(keysBefore_, cloud_.size());
    spheres.clear(nSpheres);

    // Walking the list's links makes each parcel's loads wait for the
    // previous one's: the parcels the previous step had at the same places
    // are asked of memory a few ahead (a prefetch of a parcel since freed
    // does no harm; what is read is the list's own)
    const label n = cloud_.size();
    const label nKnown = min(parcels_.size(), n);
    parcels_.setSize(n);

    // Sized once and written in place: an append a list and parcel would
    // check and update each list's size
    spheres.spheres.setSize(n);
    spheres.keys.setSize(n);
    spheres.xEnd.setSize(n);
    spheres.procOf.setSize(n, proci);
    spheres.cellOf.setSize(n);
    keysBefore_.setSize(n);

    // The mesh's entries of a parcel's position depend on each other
    // (face, its points' indices, the points): each asked for a few parcels
    // ahead of the one before, on the list's own parcels, found by walking
    // it ahead
    constexpr label ahead = 16;
    constexpr label faceAhead = 8;
    constexpr label pointsAhead = 4;
    const tetPositions::pass position(positions_);
    auto faceLead = cloud_.begin();
    auto pointsLead = cloud_.begin();
    for (label j = 0; j < faceAhead && faceLead != cloud_.end(); ++j)
    {
        ++faceLead;
        if (j < pointsAhead)
        {
            ++pointsLead;
        }
    }
    compensatedSum mass;
    label k = 0;
    for (parcelType& p : cloud_)
    {
        if (k + ahead < nKnown)
        {
            const char* next =
                reinterpret_cast<const char*>(parcels_[k + ahead]);
            // Every line it spans: a parcel need not start one
            for (size_t b = 0; b < sizeof(parcelType); b += 64)
            {
                __builtin_prefetch(next + b);
            }
            __builtin_prefetch(next + sizeof(parcelType) - 1);
        }
        if (faceLead != cloud_.end())
        {
            position.prefetchFace(*faceLead);
            ++faceLead;
        }
        if (pointsLead != cloud_.end())
        {
            position.prefetchPoints(*pointsLead);
            ++pointsLead;
        }
        parcels_[k] = &p;
        checkParcel(p);

        const point x(position(p));
        if (checkPositions && x != p.position())
        {
            FatalErrorInFunction
                << "tetPositions gives " << x << " for the parcel at "
                << p.position() << exit(FatalError);
        }
        if (!std::isfinite(magSqr(x)) || !std::isfinite(magSqr(p.U())))
        {
            FatalErrorInFunction
                << "collisionModel cohesiveHardSphere of cloud "
                << cloud_.name() << ": a parcel at " << x << " has velocity "
                << p.U() << " (the fluid or the forces upstream of the"
                << " collisions diverged)" << nl << exit(FatalError);
        }
        const labelPair key(p.origProc(), p.origId());

        const stepCollisions::sphere s
        {
            p.mass(),
            0.5*p.d(),
            x - p.U()*dt,
            p.U(),
            p.angularMomentum()/p.momentOfInertia()
        };
        mass.add(s.m);
        spheres.rMax = max(spheres.rMax, s.r);
        spheres.UMax = max(spheres.UMax, mag(s.U));
        spheres.spheres[k] = s;
        spheres.keys[k] = key;
        spheres.xEnd[k] = x;
        spheres.cellOf[k] = p.cell();
        keysBefore_[k] = key;
        ++k;
    }
    spheres.mass = mass.value();

    if (!Pstream::parRun())
    {
        if (handOff)
        {
            spheres.unMirror
            (
                handOff->keys(),
                handOff->fractions(),
                handOff->points(),
                handOff->normals(),
                dt
            );
            handOff->clearHits();
        }
        else
        {
            spheres.noneHandedOff();
        }
    }
}


template<class CloudType>
void Foam::SphereGather<CloudType>::referImages
(
    const InteractionLists<parcelType>& il,
    stepSpheres& spheres
)
{
    // The particles cell by cell: cellOrder_[cellStart_[c] .. cellStart_[c+1])
    const label nCells = cloud_.mesh().nCells();
    cellStart_ = 0;
    cellStart_.setSize(nCells + 1, label(0));
    for (const label celli : spheres.cellOf)
    {
        ++cellStart_[celli];
    }
    for (label celli = 1; celli <= nCells; ++celli)
    {
        cellStart_[celli] += cellStart_[celli - 1];
    }
    cellOrder_.setSize(spheres.cellOf.size());
    forAllReverse(spheres.cellOf, i)
    {
        cellOrder_[--cellStart_[spheres.cellOf[i]]] = i;
    }

    // Every referred cell is one of this processor's seen through a cyclic
    // transform: its particles' images follow from the lists alone, with
    // no copies of the particles
    const globalIndexAndTransform& transforms =
        cloud_.mesh().globalData().globalTransforms();
    for (const labelPair& ciat : il.cellIndexAndTransformToDistribute())
    {
        const label celli = transforms.index(ciat);
        const vector shift
        (
            -transforms.transform(transforms.transformIndex(ciat)).t()
        );
        for (label k = cellStart_[celli]; k < cellStart_[celli + 1]; ++k)
        {
            spheres.images.append(stepCollisions::image{cellOrder_[k], shift});
        }
    }
}


// ************************************************************************* //
