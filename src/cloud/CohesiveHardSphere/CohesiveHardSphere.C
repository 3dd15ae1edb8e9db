/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CohesiveHardSphere.H"
#include "wallPolyPatch.H"
#include "PstreamBuffers.H"
#include "HashTable.H"
#include "OStringStream.H"

#include <chrono>

// * * * * * * * * * * * * * * * Private Classes * * * * * * * * * * * * * * //

template<class CloudType>
class Foam::CohesiveHardSphere<CloudType>::cellWallFaces
:
    public stepCollisions::wallSource
{
    //- Cells of this processor's particles: halo spheres have no walls here
    const DynamicList<label>& cellOf_;
    const labelListList& cellWalls_;
    const List<stepCollisions::wallFace>& walls_;

public:

    cellWallFaces
    (
        const DynamicList<label>& cellOf,
        const labelListList& cellWalls,
        const List<stepCollisions::wallFace>& walls
    )
    :
        cellOf_(cellOf),
        cellWalls_(cellWalls),
        walls_(walls)
    {}

    virtual const labelUList& wallFaces(const label i) const
    {
        if (i < cellOf_.size())
        {
            return cellWalls_[cellOf_[i]];
        }
        return labelUList::null();
    }

    virtual const List<stepCollisions::wallFace>& walls() const
    {
        return walls_;
    }
};


namespace Foam
{

//- Wall-clock time of the phases of one step, printed when active
class phaseTimer
{
    const bool active_;
    std::chrono::steady_clock::time_point last_;
    OStringStream laps_;

public:

    explicit phaseTimer(const bool active)
    :
        active_(active),
        last_(std::chrono::steady_clock::now())
    {}

    void lap(const char* phase)
    {
        if (active_)
        {
            const auto now = std::chrono::steady_clock::now();
            laps_<< ' ' << phase << ' '
                << 1e3*std::chrono::duration<double>(now - last_).count();
            last_ = now;
        }
    }

    ~phaseTimer()
    {
        if (active_)
        {
            Info<< "    cohesiveHardSphere: ms" << laps_.str().c_str() << endl;
        }
    }
};

} // End namespace Foam


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::checkCase() const
{
    const CloudType& cloud = this->owner();

    // Images are translations: periodicTranslations refuses rotational cyclics
    periodicTranslations(cloud.mesh());

    if (!cloud.solution().transient())
    {
        FatalErrorInFunction
            << "collisionModel cohesiveHardSphere of cloud " << cloud.name()
            << " needs a transient cloud (solution { transient yes; })"
            << nl << exit(FatalError);
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::checkParcel
(
    const parcelType& p
) const
{
    if (mag(p.nParticle() - 1) > 1e-9)
    {
        FatalErrorInFunction
            << "collisionModel cohesiveHardSphere of cloud "
            << this->owner().name() << ": a parcel at " << p.position()
            << " carries nParticle = " << p.nParticle() << " particles."
            << " Every parcel must be one particle: inject with"
            << " parcelBasisType fixed and nParticle 1." << nl
            << exit(FatalError);
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::buildInteractionLists
(
    const scalar range
)
{
    const CloudType& cloud = this->owner();
    const polyMesh& mesh = cloud.mesh();

    Info<< "    cohesiveHardSphere: neighbour range " << range << " m" << endl;

    // Images are of the nearest period only
    const periodicTranslations periods(mesh);
    for (const vector& t : periods.translations())
    {
        if (range > 0.5*mag(t))
        {
            WarningInFunction
                << "The neighbour range " << range << " m exceeds half the"
                << " periodic length " << mag(t) << " m: particles move so far"
                << " in a step that contacts with images beyond the nearest"
                << " period can be missed. Reduce deltaT." << endl;
            break;
        }
    }

    il_.reset
    (
        new InteractionLists<parcelType>(mesh, range, false, cloud.U().name())
    );
    range_ = range;

    const labelListList& dwfil = il_->dwfil();
    cellWalls_.setSize(mesh.nCells());
    forAll(dwfil, celli)
    {
        cellWalls_[celli].setSize(dwfil[celli].size());
        forAll(dwfil[celli], i)
        {
            cellWalls_[celli][i] = wallOfFace_[dwfil[celli][i]];
        }
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::referParticles()
{
    // The particles cell by cell: cellOrder_[cellStart_[c] .. cellStart_[c+1])
    const label nCells = this->owner().mesh().nCells();
    cellStart_ = 0;
    cellStart_.setSize(nCells + 1, label(0));
    for (const label celli : cellOf_)
    {
        ++cellStart_[celli];
    }
    for (label celli = 1; celli <= nCells; ++celli)
    {
        cellStart_[celli] += cellStart_[celli - 1];
    }
    cellOrder_.setSize(cellOf_.size());
    forAllReverse(cellOf_, i)
    {
        cellOrder_[--cellStart_[cellOf_[i]]] = i;
    }

    CloudType& cloud = this->owner();
    const scalar dt = cloud.solution().trackTime();
    const globalIndexAndTransform& transforms =
        cloud.mesh().globalData().globalTransforms();

    // Undecomposed, every referred cell is one of this processor's seen
    // through a cyclic transform: its particles' images follow from the
    // lists alone, with no copies of the particles
    if (!Pstream::parRun())
    {
        for
        (
            const labelPair& ciat
          : il_->cellIndexAndTransformToDistribute()
        )
        {
            const label celli = transforms.index(ciat);
            const vector shift
            (
                -transforms.transform(transforms.transformIndex(ciat)).t()
            );
            for (label k = cellStart_[celli]; k < cellStart_[celli + 1]; ++k)
            {
                images_.append(stepCollisions::image{cellOrder_[k], shift});
            }
        }
        return;
    }

    typedef HashTable<label, labelPair, labelPair::Hash<>> keyTable;

    // This processor's particles in the cells it refers, by key
    keyTable localIndex;
    for
    (
        const labelPair& ciat
      : il_->cellIndexAndTransformToDistribute()
    )
    {
        const label celli = transforms.index(ciat);
        for (label k = cellStart_[celli]; k < cellStart_[celli + 1]; ++k)
        {
            localIndex.set(keys_[cellOrder_[k]], cellOrder_[k]);
        }
    }

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    const label startOfRequests = Pstream::nRequests();
    il_->sendReferredData(cloud.cellOccupancy(), pBufs);
    il_->receiveReferredData(pBufs, startOfRequests);

    // A referred particle is an image of one of this processor's, or of a
    // halo sphere met before, or a new halo sphere
    keyTable haloIndex;
    for (const IDLList<parcelType>& refCell : il_->referredParticles())
    {
        for (const parcelType& q : refCell)
        {
            const labelPair key(q.origProc(), q.origId());
            const point x(q.position());

            label j = localIndex.lookup(key, -1);
            if (j >= 0)
            {
                images_.append(stepCollisions::image{j, x - xEnd_[j]});
                continue;
            }

            j = haloIndex.lookup(key, -1);
            if (j >= 0)
            {
                const stepCollisions::sphere& s = spheres_[j];
                images_.append(stepCollisions::image{j, x - (s.x + s.U*dt)});
                continue;
            }

            haloIndex.insert(key, spheres_.size());
            keys_.append(key);
            spheres_.append
            (
                stepCollisions::sphere
                {
                    q.mass(),
                    0.5*q.d(),
                    x - q.U()*dt,
                    q.U(),
                    q.angularMomentum()/q.momentOfInertia()
                }
            );
        }
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::writeCounts
(
    const stepCollisions::counts& step
)
{
    collisions_ += step.collisions;
    bounces_ += step.bounces;
    agglomerations_ += step.agglomerations;
    repeats_ += step.repeats;
    wallCollisions_ += step.wallCollisions;

    const label nParcels = returnReduce(this->owner().size(), sumOp<label>());

    Info<< "    cohesiveHardSphere: " << step.collisions << " collisions ("
        << step.bounces << " bounces, " << step.agglomerations
        << " agglomerations, " << step.repeats << " repeats), "
        << step.wallCollisions << " wall collisions; cumulative "
        << collisions_ << " collisions, " << agglomerations_
        << " agglomerations, " << wallCollisions_ << " wall collisions"
        << endl;

    if (step.overlapping)
    {
        Info<< "    cohesiveHardSphere: " << step.overlapping
            << " pairs collided while overlapping" << endl;
    }
    if (step.capped)
    {
        WarningInFunction
            << step.capped << " contacts not collided in this step: a"
            << " particle reached " << stepCollisions::maxCollisionsPerSphere
            << " collisions in one step (inelastic collapse?)" << endl;
    }

    if (Pstream::master())
    {
        OFstream& os = file_.file();
        os  << this->owner().db().time().timeName() << tab
            << collisions_ << tab << bounces_ << tab << agglomerations_ << tab
            << repeats_ << tab << wallCollisions_ << tab << nParcels << endl;
    }

    if (this->writeTime())
    {
        this->setModelProperty("collisions", collisions_);
        this->setModelProperty("bounces", bounces_);
        this->setModelProperty("agglomerations", agglomerations_);
        this->setModelProperty("repeats", repeats_);
        this->setModelProperty("wallCollisions", wallCollisions_);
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
    mover_(owner),
    injector_(owner, mover_),
    il_(),
    range_(0),
    walls_(),
    wallOfFace_(),
    cellWalls_(),
    parcels_(),
    cellOf_(),
    cellStart_(),
    cellOrder_(),
    spheres_(),
    xEnd_(),
    keys_(),
    images_(),
    wallSource_(new cellWallFaces(cellOf_, cellWalls_, walls_)),
    step_(new stepCollisions(law_, *wallSource_)),
    collisions_(0),
    bounces_(0),
    agglomerations_(0),
    repeats_(0),
    wallCollisions_(0),
    file_
    (
        owner.mesh(),
        fileName(owner.name())/typeName,
        "collisions",
        this->coeffDict()
    )
{
    checkCase();

    // Counts of the run this one continues
    this->getModelProperty("collisions", collisions_);
    this->getModelProperty("bounces", bounces_);
    this->getModelProperty("agglomerations", agglomerations_);
    this->getModelProperty("repeats", repeats_);
    this->getModelProperty("wallCollisions", wallCollisions_);

    const polyMesh& mesh = owner.mesh();
    DynamicList<stepCollisions::wallFace> walls;
    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        if (isA<wallPolyPatch>(patch))
        {
            forAll(patch, i)
            {
                const label facei = patch.start() + i;
                wallOfFace_.insert(facei, walls.size());
                walls.append
                (
                    stepCollisions::wallFace
                    {
                        mesh.faceCentres()[facei],
                        mesh.faceAreas()[facei]/mag(mesh.faceAreas()[facei]),
                        mesh.faces()[facei].points(mesh.points())
                    }
                );
            }
        }
    }
    walls_.transfer(walls);

    if (Pstream::master())
    {
        OFstream& os = file_.file();
        file_.writeHeader(os, "cohesiveHardSphere collisions, cumulative");
        file_.writeCommented(os, "Time");
        for
        (
            const char* column
          : {"collisions", "bounces", "agglomerations", "repeats",
             "wallCollisions", "parcels"}
        )
        {
            os  << tab << column;
        }
        os  << endl;
    }
}


template<class CloudType>
Foam::CohesiveHardSphere<CloudType>::CohesiveHardSphere
(
    const CohesiveHardSphere<CloudType>& cm
)
:
    CollisionModel<CloudType>(cm),
    law_(cm.law_),
    mover_(const_cast<CloudType&>(cm.owner())),
    injector_(const_cast<CloudType&>(cm.owner()), mover_),
    file_(cm.file_)
{
    NotImplemented;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::collide()
{
    CloudType& cloud = this->owner();
    const polyMesh& mesh = cloud.mesh();
    const scalar dt = cloud.solution().trackTime();

    List<DynamicList<parcelType*>>& occupancy = cloud.cellOccupancy();

    // With the debug switch on, where the step's time goes
    phaseTimer timer(debug);

    // The step's particles at the start of their straight paths through the
    // step, in the cloud's order (the order of their storage)
    parcels_.clear();
    cellOf_.clear();
    spheres_.clear();
    xEnd_.clear();
    keys_.clear();
    images_.clear();

    scalar rMax = 0;
    scalar UMax = 0;
    for (parcelType& p : cloud)
    {
        checkParcel(p);

        const point x(p.position());
        if (!std::isfinite(magSqr(x)) || !std::isfinite(magSqr(p.U())))
        {
            FatalErrorInFunction
                << "collisionModel cohesiveHardSphere of cloud " << cloud.name()
                << ": a parcel at " << x << " has velocity " << p.U()
                << " (the fluid or the forces upstream of the collisions"
                << " diverged)" << nl << exit(FatalError);
        }
        const scalar r = 0.5*p.d();
        spheres_.append
        (
            stepCollisions::sphere
            {
                p.mass(),
                r,
                x - p.U()*dt,
                p.U(),
                p.angularMomentum()/p.momentOfInertia()
            }
        );
        xEnd_.append(x);
        keys_.append(labelPair(p.origProc(), p.origId()));
        parcels_.append(&p);
        cellOf_.append(p.cell());

        rMax = max(rMax, r);
        UMax = max(UMax, mag(p.U()));
    }
    const label n = parcels_.size();
    timer.lap("gather");

    // Reach within the step: contact plus both particles' paths, doubled
    // for paths changed by collisions; the same on every processor
    reduce(rMax, maxOp<scalar>());
    reduce(UMax, maxOp<scalar>());
    const scalar range = 2*rMax + 4*UMax*dt;
    if (rMax > 0 && (!il_.valid() || range > range_))
    {
        // Particles pick up the fluid's speed: allow for it at once rather
        // than rebuild as they do
        const scalar UFluid = gMax(mag(cloud.U())().primitiveField());
        buildInteractionLists(1.5*max(range, 2*rMax + 4*UFluid*dt));
    }

    // Spheres after this processor's are halo spheres, copies of the
    // neighbouring processors' particles
    if (il_.valid() && (Pstream::parRun() || il_->ril().size()))
    {
        referParticles();
    }
    const label nGiven = spheres_.size();
    timer.lap("neighbours");

    stepCollisions& step = *step_;
    step.run(dt, spheres_, keys_, n, images_);
    timer.lap("events");

    // This processor's particles that collided: new velocity and spin, and
    // moved to where their new paths end
    DynamicList<parcelType*> parents;
    for (label i = 0; i < n; ++i)
    {
        parcelType& p = *parcels_[i];

        if (!step.alive(i))
        {
            parents.append(&p);
        }
        else if (step.changed(i))
        {
            const stepCollisions::sphere s(step.final(i));
            p.U() = s.U;
            p.angularMomentum() = p.momentOfInertia()*s.omega;
            mover_.add(p, s.x - xEnd_[i]);
        }
    }

    // Agglomerates, each on the processor of its parent of the smallest key
    DynamicList<parcelType*> agglomerates;
    for (label k = nGiven; k < step.size(); ++k)
    {
        if (step.alive(k) && step.owned(k))
        {
            const stepCollisions::sphere s(step.final(k));
            const stepCollisions::image o(step.origin(k));
            agglomerates.append
            (
                &injector_.inject
                (
                    s,
                    *parcels_[o.index],
                    s.x - (xEnd_[o.index] + o.shift)
                )
            );
        }
    }

    // The occupancy holds no removed parcel and every new one (as after
    // the cloud's own injection, moved parcels keep their old cells until
    // the cloud rebuilds it); parcels that leave for another processor
    // make a decomposed run rebuild it
    for (parcelType* pPtr : parents)
    {
        DynamicList<parcelType*>& cellParcels = occupancy[pPtr->cell()];
        const label k = cellParcels.find(pPtr);
        cellParcels[k] = cellParcels.last();
        cellParcels.remove();
        injector_.remove(*pPtr);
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
        for (DynamicList<parcelType*>& cellParcels : occupancy)
        {
            cellParcels.clear();
        }
        for (parcelType& p : cloud)
        {
            occupancy[p.cell()].append(&p);
        }
    }
    else
    {
        for (parcelType* pPtr : agglomerates)
        {
            occupancy[pPtr->cell()].append(pPtr);
        }
    }

    timer.lap("update");

    stepCollisions::counts counts(step.stepCounts());
    for
    (
        label* count
      : {&counts.collisions, &counts.bounces, &counts.agglomerations,
         &counts.repeats, &counts.wallCollisions, &counts.overlapping,
         &counts.capped}
    )
    {
        reduce(*count, sumOp<label>());
    }

    writeCounts(counts);
    timer.lap("counters");
}


// ************************************************************************* //
