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
#include "OStringStream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::SphereGather<CloudType>::stop
(
    const parcelType& p,
    const point& x,
    const std::string& what,
    const std::string& fix
) const
{
    FatalErrorInFunction
        << "collisionModel cohesiveHardSphere of cloud " << cloud_.name()
        << ": the particle (origProc " << p.origProc() << ", origId "
        << p.origId() << ") at " << x << ' ' << what.c_str() << ". "
        << fix.c_str() << nl << exit(FatalError);
}


template<class CloudType>
void Foam::SphereGather<CloudType>::checkParcel
(
    const parcelType& p,
    const point& x
) const
{
    // One test of each kind passes for every valid parcel: the messages
    // are made only for a bad one. Vectors are tested by component, below
    // a bound whose square does not overflow (FOAM_SIGFPE traps that)
    auto bounded = [](const vector& v, const scalar scale)
    {
        const scalar bound = 1e150*scale;
        return mag(v.x()) < bound && mag(v.y()) < bound && mag(v.z()) < bound;
    };
    const scalar d = p.d();
    const scalar rho = p.rho();
    const bool valid =
        mag(p.nParticle() - 1) <= 1e-9
     && d > 0 && d < GREAT
     && rho > 0 && rho < GREAT
     && bounded(x, 1)
     && bounded(p.U(), 1)
     && bounded(p.angularMomentum(), p.momentOfInertia());
    if (valid)
    {
        return;
    }

    OStringStream value;
    if (mag(p.nParticle() - 1) > 1e-9)
    {
        value << "carries nParticle = " << p.nParticle() << " particles";
        stop
        (
            p, x, value.str(),
            "Every parcel must be one particle: inject with parcelBasisType"
            " fixed and nParticle 1."
        );
    }
    if (!(d > 0 && d < GREAT))
    {
        value << "has diameter d = " << d << " m";
        stop
        (
            p, x, value.str(),
            "Every particle needs a positive, finite diameter: check the"
            " injection's sizes (its sizeDistribution, or the d of its"
            " table of particles) and their units."
        );
    }
    if (!(rho > 0 && rho < GREAT))
    {
        value << "has density rho = " << rho << " kg/m3";
        stop
        (
            p, x, value.str(),
            "Every particle needs a positive, finite density: check rho0 of"
            " the cloud's constantProperties, or the rho of the injection's"
            " table of particles."
        );
    }
    value << "has position " << x << " m, velocity " << p.U()
        << " m/s and angular momentum " << p.angularMomentum()
        << " kg m2/s (moment of inertia " << p.momentOfInertia()
        << " kg m2), not all finite (each component of the position, the"
        << " velocity and the spin below 1e150)";
    stop
    (
        p, x, value.str(),
        "Where the particle was injected so, check the injection's values;"
        " where it was finite before, the fluid or the forces upstream of"
        " the collisions diverged."
    );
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
    firstStep_(true),
    checkedCount_(-1),
    cellStart_(),
    cellOrder_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::SphereGather<CloudType>::checkInjected() const
{
    // Most steps inject nothing
    const label count = particle::particleCount_;
    if (count == checkedCount_)
    {
        return;
    }
    const label proci = Pstream::myProcNo();
    for (const parcelType& p : cloud_)
    {
        if
        (
            checkedCount_ < 0
         || (p.origProc() == proci && p.origId() >= checkedCount_)
        )
        {
            checkParcel(p, p.position());
        }
    }
    checkedCount_ = count;
}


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
        if (injected(p) && p.age() > dt*(1 + 1e-9))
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
    spheres.appeared.setSize(n);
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

        const point x(position(p));
        if (checkPositions && x != p.position())
        {
            FatalErrorInFunction
                << "tetPositions gives " << x << " for the parcel at "
                << p.position() << exit(FatalError);
        }
        checkParcel(p, x);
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
        spheres.appeared[k] = isNew(p, dt) ? max(dt - p.age(), scalar(0)) : -1;
        keysBefore_[k] = key;
        ++k;
    }
    spheres.mass = mass.value();
    firstStep_ = false;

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
            spheres.resetPathChanged();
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
