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

// * * * * * * * * * * * * * * * Private Classes * * * * * * * * * * * * * * //

template<class CloudType>
class Foam::CohesiveHardSphere<CloudType>::cellWallFaces
:
    public stepCollisions::wallSource
{
    //- Spheres that are this processor's: halo spheres have no walls here
    const label nOwned_;
    const labelList& cellOf_;
    const labelListList& cellWalls_;
    const List<stepCollisions::wallFace>& walls_;

public:

    cellWallFaces
    (
        const label nOwned,
        const labelList& cellOf,
        const labelListList& cellWalls,
        const List<stepCollisions::wallFace>& walls
    )
    :
        nOwned_(nOwned),
        cellOf_(cellOf),
        cellWalls_(cellWalls),
        walls_(walls)
    {}

    virtual void wallFaces(const label i, DynamicList<label>& faces) const
    {
        if (i < nOwned_)
        {
            faces.append(cellWalls_[cellOf_[i]]);
        }
    }

    virtual const List<stepCollisions::wallFace>& walls() const
    {
        return walls_;
    }
};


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
void Foam::CohesiveHardSphere<CloudType>::referParticles
(
    const labelList& cellStart,
    const UList<parcelType*>& parcels,
    const UList<point>& xEnd,
    DynamicList<labelPair>& keys,
    DynamicList<stepCollisions::sphere>& spheres,
    DynamicList<stepCollisions::image>& images
)
{
    CloudType& cloud = this->owner();
    const scalar dt = cloud.solution().trackTime();
    const globalIndexAndTransform& transforms =
        cloud.mesh().globalData().globalTransforms();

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
        for (label j = cellStart[celli]; j < cellStart[celli + 1]; ++j)
        {
            localIndex.set(keys[j], j);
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
                images.append(stepCollisions::image{j, x - xEnd[j]});
                continue;
            }

            j = haloIndex.lookup(key, -1);
            if (j >= 0)
            {
                const stepCollisions::sphere& s = spheres[j];
                images.append(stepCollisions::image{j, x - (s.x + s.U*dt)});
                continue;
            }

            haloIndex.insert(key, spheres.size());
            keys.append(key);
            spheres.append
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

    // The step's particles, cell by cell, at the start of their straight
    // paths through the step
    const label n = cloud.size();
    List<parcelType*> parcels(n);
    labelList cellOf(n);
    labelList cellStart(mesh.nCells() + 1);
    List<stepCollisions::sphere> spheres(n);
    List<point> xEnd(n);

    scalar rMax = 0;
    scalar UMax = 0;
    label i = 0;
    forAll(occupancy, celli)
    {
        cellStart[celli] = i;
        for (parcelType* pPtr : occupancy[celli])
        {
            parcelType& p = *pPtr;
            checkParcel(p);

            stepCollisions::sphere& s = spheres[i];
            xEnd[i] = p.position();
            s.m = p.mass();
            s.r = 0.5*p.d();
            s.U = p.U();
            s.x = xEnd[i] - s.U*dt;
            s.omega = p.angularMomentum()/p.momentOfInertia();

            parcels[i] = pPtr;
            cellOf[i] = celli;

            rMax = max(rMax, s.r);
            UMax = max(UMax, mag(s.U));
            ++i;
        }
    }
    cellStart[mesh.nCells()] = i;

    if (i != n)
    {
        FatalErrorInFunction
            << "The cell occupancy of cloud " << cloud.name() << " holds " << i
            << " parcels, the cloud " << n << nl << exit(FatalError);
    }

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

    // Keys over all processors; the spheres after this processor's are
    // halo spheres, copies of the neighbouring processors' particles
    DynamicList<labelPair> keys(n);
    forAll(parcels, i)
    {
        keys.append(labelPair(parcels[i]->origProc(), parcels[i]->origId()));
    }
    DynamicList<stepCollisions::sphere> allSpheres(std::move(spheres));
    DynamicList<stepCollisions::image> images;

    if (il_.valid() && (Pstream::parRun() || il_->ril().size()))
    {
        referParticles(cellStart, parcels, xEnd, keys, allSpheres, images);
    }

    const cellWallFaces source(n, cellOf, cellWalls_, walls_);

    stepCollisions step(law_, source, dt, allSpheres, keys, n, images);
    step.run();

    // This processor's particles that collided: new velocity and spin, and
    // moved to where their new paths end
    DynamicList<parcelType*> parents;
    for (label i = 0; i < n; ++i)
    {
        parcelType& p = *parcels[i];

        if (!step.alive(i))
        {
            parents.append(&p);
        }
        else if (step.changed(i))
        {
            const stepCollisions::sphere s(step.final(i));
            p.U() = s.U;
            p.angularMomentum() = p.momentOfInertia()*s.omega;
            mover_.add(p, s.x - xEnd[i]);
        }
    }

    // Agglomerates, each on the processor of its parent of the smallest key
    for (label k = allSpheres.size(); k < step.size(); ++k)
    {
        if (step.alive(k) && step.owned(k))
        {
            const stepCollisions::sphere s(step.final(k));
            const stepCollisions::image o(step.origin(k));
            injector_.inject
            (
                s,
                *parcels[o.index],
                s.x - (xEnd[o.index] + o.shift)
            );
        }
    }

    for (parcelType* pPtr : parents)
    {
        injector_.remove(*pPtr);
    }

    const label stopped = mover_.move();
    if (stopped)
    {
        WarningInFunction
            << stopped << " particles met a boundary while moved to the new"
            << " ends of their paths, and stopped there" << endl;
    }

    // Keep the occupancy true to the cloud (updateCellOccupancy is not ours)
    if (parents.size() || Pstream::parRun())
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
}


// ************************************************************************* //
