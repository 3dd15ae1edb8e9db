/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CohesiveHardSphere.H"
#include "meshWallFaces.H"
#include "wallPolyPatch.H"
#include "PstreamBuffers.H"
#include "HashTable.H"
#include "HashSet.H"
#include "OStringStream.H"
#include "mathematicalConstants.H"
#include "profiling.H"

#ifdef __GLIBC__
    #include <malloc.h>
#endif

// * * * * * * * * * * * * * * * Private Classes * * * * * * * * * * * * * //

template<class CloudType>
class Foam::CohesiveHardSphere<CloudType>::cellWallFaces
:
    public stepCollisions::wallSource
{
    const List<stepCollisions::wallFace>& walls_;
    const List<labelListList>& cellWalls_;
    const List<List<List<stepCollisions::wallPlane>>>& cellPlanes_;
    const stepInput& input_;
    mutable DynamicList<label> near_;

    const labelList& cellWallsOf(const label i) const
    {
        return cellWalls_[input_.procOf[i]][input_.cellOf[i]];
    }

public:

    cellWallFaces
    (
        const List<stepCollisions::wallFace>& walls,
        const List<labelListList>& cellWalls,
        const List<List<List<stepCollisions::wallPlane>>>& cellPlanes,
        const stepInput& input
    )
    :
        walls_(walls),
        cellWalls_(cellWalls),
        cellPlanes_(cellPlanes),
        input_(input),
        near_()
    {}

    virtual const labelUList& wallFaces(const label i) const
    {
        return cellWallsOf(i);
    }

    virtual const UList<stepCollisions::wallPlane>& wallPlanes
    (
        const label i
    ) const
    {
        return cellPlanes_[input_.procOf[i]][input_.cellOf[i]];
    }

    virtual const labelUList& nearWalls(const label n) const
    {
        clearWithRoom(near_, n/8);
        for (label i = 0; i < n; ++i)
        {
            if (cellWallsOf(i).size())
            {
                near_.append(i);
            }
        }
        return near_;
    }

    virtual const List<stepCollisions::wallFace>& walls() const
    {
        return walls_;
    }
};


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::stepInput::clear
(
    const label nSpheres
)
{
    clearWithRoom(spheres, nSpheres);
    clearWithRoom(keys, nSpheres);
    clearWithRoom(xEnd, nSpheres);
    clearWithRoom(procOf, nSpheres);
    clearWithRoom(cellOf, nSpheres);
    images.clear();
    mass = 0;
    rMax = 0;
    UMax = 0;
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::stepOutcome::clear()
{
    removed.clear();
    moved.clear();
    U.clear();
    omega.clear();
    displacement.clear();
    agglomerates.clear();
    parent.clear();
    toCentre.clear();
}


namespace Foam
{

//- Whether the cloud keeps its cell occupancy. It builds it for the
//  models that ask and then rebuilds it every step, which costs the
//  tracking a pass over the cloud; a serial run of this model only mends
//  it for others, so it does not ask. (A pointer to the protected member,
//  formed in a class derived from the cloud, reads it on any cloud.)
template<class CloudType>
struct cellOccupancyKept
:
    public CloudType
{
    static bool kept(const CloudType& cloud)
    {
        return (cloud.*&cellOccupancyKept::cellOccupancyPtr_).valid();
    }
};

} // End namespace Foam


namespace
{

// Spheres between processors: 11 scalars each
void writeSpheres
(
    Foam::Ostream& os,
    const Foam::UList<Foam::stepCollisions::sphere>& spheres
)
{
    Foam::scalarList data(11*spheres.size());
    Foam::label k = 0;
    for (const Foam::stepCollisions::sphere& s : spheres)
    {
        data[k++] = s.m;
        data[k++] = s.r;
        for (const Foam::vector* v : {&s.x, &s.U, &s.omega})
        {
            for (Foam::direction d = 0; d < 3; ++d)
            {
                data[k++] = (*v)[d];
            }
        }
    }
    os  << data;
}


void readSpheres
(
    Foam::Istream& is,
    Foam::DynamicList<Foam::stepCollisions::sphere>& spheres
)
{
    const Foam::scalarList data(is);
    for (Foam::label k = 0; k < data.size(); k += 11)
    {
        spheres.append
        (
            Foam::stepCollisions::sphere
            {
                data[k],
                data[k + 1],
                Foam::vector(data[k + 2], data[k + 3], data[k + 4]),
                Foam::vector(data[k + 5], data[k + 6], data[k + 7]),
                Foam::vector(data[k + 8], data[k + 9], data[k + 10])
            }
        );
    }
}

// Compensated (Kahan) sum: the books hold to 1e-12 on any number of
// parcels, whatever their order
class compensatedSum
{
    Foam::scalar sum_ = 0;
    Foam::scalar carry_ = 0;

public:

    void add(const Foam::scalar x)
    {
        const Foam::scalar y = x - carry_;
        const Foam::scalar t = sum_ + y;
        carry_ = (t - sum_) - y;
        sum_ = t;
    }

    Foam::scalar value() const
    {
        return sum_;
    }
};

} // End anonymous namespace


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
void Foam::CohesiveHardSphere<CloudType>::readWalls()
{
    CloudType& cloud = this->owner();
    const polyBoundaryMesh& patches = cloud.mesh().boundaryMesh();
    patchLaw_.setSize(patches.size(), label(-1));

    handOff_ = dynamic_cast<wallInteraction*>(&cloud.patchInteraction());

    const dictionary* walls =
        this->coeffDict().findDict("walls", keyType::LITERAL);
    if (!walls)
    {
        Info<< "    cohesiveHardSphere: no walls dictionary: smooth elastic"
            << " walls (restitution 1, no friction, no adhesion), as the"
            << " paper's" << endl;
        return;
    }

    if (!handOff_)
    {
        const dictionary& models = cloud.subModelProperties();
        FatalIOErrorInFunction(models)
            << "Bad value of keyword 'patchInteractionModel' in dictionary "
            << models.name() << ": patchInteractionModel = "
            << models.get<word>("patchInteractionModel")
            << " would apply a wall law of its own where a particle's centre"
            << " reaches a wall within a step, beside the walls law of "
            << walls->name() << "; use patchInteractionModel"
            << " cohesiveHardSphere, which hands those hits to the walls"
            << " law" << nl << exit(FatalIOError);
    }

    // Every override names a wall patch or a group of wall patches
    wordList wallPatches;
    for (const polyPatch& pp : patches)
    {
        if (isA<wallPolyPatch>(pp))
        {
            wallPatches.append(pp.name());
        }
    }
    const dictionary* overrides = walls->findDict("patches", keyType::LITERAL);
    if (overrides)
    {
        for (const entry& e : *overrides)
        {
            bool named = false;
            for (const polyPatch& pp : patches)
            {
                named = named
                 || (
                        isA<wallPolyPatch>(pp)
                     && (pp.name() == e.keyword() || pp.inGroup(e.keyword()))
                    );
            }
            if (!named || !e.isDict())
            {
                FatalIOErrorInFunction(*overrides)
                    << "Bad entry '" << e.keyword() << "' in dictionary "
                    << overrides->name() << ": it must be a dictionary named"
                    << " after a wall patch or a group of wall patches; the"
                    << " wall patches are " << wallPatches << nl
                    << exit(FatalIOError);
            }
        }
    }

    // The plane of a 2-D mesh, in which the walls tilt
    vector planeNormal(Zero);
    if (cloud.mesh().nSolutionD() == 2)
    {
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (cloud.mesh().solutionD()[d] < 0)
            {
                planeNormal[d] = 1;
            }
        }
    }

    // One law for the walls dictionary, one for each override in use
    HashTable<label, word> lawOf;
    auto lawFor = [&](const dictionary& coeffs)
    {
        label lawi = lawOf.lookup(coeffs.name(), -1);
        if (lawi < 0)
        {
            lawi = wallLaws_.size();
            wallLaws_.append
            (
                new cohesiveHardSphereWallLaw
                (
                    coeffs,
                    this->coeffDict(),
                    cloud.constProps().dict(),
                    planeNormal
                )
            );
            lawOf.insert(coeffs.name(), lawi);
        }
        return lawi;
    };
    lawFor(cohesiveHardSphereWallLaw::coeffsFor(*walls, word::null, wordList()));

    for (const polyPatch& pp : patches)
    {
        if (isA<wallPolyPatch>(pp))
        {
            const dictionary coeffs
            (
                cohesiveHardSphereWallLaw::coeffsFor
                (
                    *walls,
                    pp.name(),
                    pp.inGroups()
                )
            );
            const label lawi = lawFor(coeffs);
            patchLaw_[pp.index()] = lawi;
            const cohesiveHardSphereWallLaw& law = wallLaws_[lawi];
            Info<< "    cohesiveHardSphere: wall " << pp.name() << ": e "
                << law.e() << ", f " << law.f() << ", cohesion "
                << coeffs.get<word>("cohesion") << ", roughness "
                << law.roughness()*180/constant::mathematical::pi
                << " deg (" << coeffs.name() << ")" << endl;
        }
    }

    bool rough = false;
    for (const cohesiveHardSphereWallLaw& law : wallLaws_)
    {
        rough = rough || law.roughness() > 0;
    }
    if (rough)
    {
        // The draws of the run this one continues
        label draws = 0;
        this->getModelProperty("roughnessDraws", draws);
        deviates_.reset
        (
            new normalDeviates(walls->get<label>("seed", keyType::LITERAL), draws)
        );
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::unMirror
(
    const UList<labelPair>& keys,
    const UList<scalar>& fractions,
    const UList<point>& points,
    const UList<vector>& normals,
    const scalar dt
)
{
    handedOff_ = boolList(input_.spheres.size(), false);
    if (keys.empty())
    {
        return;
    }

    typedef HashTable<label, labelPair, labelPair::Hash<>> keyTable;
    keyTable indexOf;
    forAll(input_.keys, i)
    {
        indexOf.set(input_.keys[i], i);
    }

    // The unobstructed end of each path, the latest reflection undone
    // first
    Map<point> endOf;
    labelList order;
    sortedOrder(fractions, order);
    forAllReverse(order, k)
    {
        const label hit = order[k];
        const label i = indexOf.lookup(keys[hit], -1);
        if (i < 0)
        {
            FatalErrorInFunction
                << "Particle " << keys[hit] << " hit a wall in the tracking"
                << " but is not in the cloud" << exit(FatalError);
        }
        if (!endOf.found(i))
        {
            endOf.set(i, input_.xEnd[i]);
        }
        const vector& n = normals[hit];
        point& x = endOf[i];
        x -= 2*((x - points[hit]) & n)*n;
        vector& U = input_.spheres[i].U;
        U -= 2*(U & n)*n;
    }

    forAllConstIters(endOf, iter)
    {
        sphere& s = input_.spheres[iter.key()];
        s.x = iter.val() - s.U*dt;
        handedOff_[iter.key()] = true;
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::collectMeshWalls()
{
    const polyMesh& mesh = this->owner().mesh();

    DynamicList<stepCollisions::wallFace> walls;
    for (const label facei : meshWallFaces(mesh))
    {
        const label patchi = mesh.boundaryMesh().whichPatch(facei);
        wallOfFace_.insert(facei, walls.size());
        walls.append
        (
            stepCollisions::wallFace
            {
                mesh.faceCentres()[facei],
                mesh.faceAreas()[facei]/mag(mesh.faceAreas()[facei]),
                mesh.faces()[facei].points(mesh.points()),
                patchLaw_[patchi],
                patchi
            }
        );
    }
    meshWalls_.transfer(walls);
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::localWalls
(
    List<stepCollisions::wallFace>& walls,
    labelListList& cellWalls
) const
{
    const List<referredWallFace>& referred = il_->referredWallFaces();
    const label nMesh = meshWalls_.size();

    walls.setSize(nMesh + referred.size());
    SubList<stepCollisions::wallFace>(walls, nMesh) = meshWalls_;
    forAll(referred, i)
    {
        const pointField& pts = referred[i].points();
        const vector area(referred[i].areaNormal(pts));
        walls[nMesh + i] = stepCollisions::wallFace
        {
            referred[i].centre(pts),
            area/mag(area),
            pts,
            patchLaw_[referred[i].patchIndex()],
            referred[i].patchIndex()
        };
    }

    // InteractionLists' range counts two spheres' reaches (contact and
    // both paths): a wall is touched by one sphere, within half of it
    const scalar reach = 0.5*range_;
    List<boundBox> wallBb(walls.size());
    forAll(walls, w)
    {
        wallBb[w] = boundBox(walls[w].points, false);
    }

    const polyMesh& mesh = this->owner().mesh();
    const labelListList& dwfil = il_->dwfil();
    const labelListList& rwfilInverse = il_->rwfilInverse();
    cellWalls.setSize(dwfil.size());
    forAll(dwfil, celli)
    {
        boundBox cellBb;
        for (const label facei : mesh.cells()[celli])
        {
            for (const label pointi : mesh.faces()[facei])
            {
                cellBb.add(mesh.points()[pointi]);
            }
        }
        cellBb.min() -= vector::uniform(reach);
        cellBb.max() += vector::uniform(reach);

        labelList& cw = cellWalls[celli];
        cw.setSize(dwfil[celli].size() + rwfilInverse[celli].size());
        label k = 0;
        auto keep = [&](const label w)
        {
            if (wallBb[w].overlaps(cellBb))
            {
                cw[k++] = w;
            }
        };
        for (const label facei : dwfil[celli])
        {
            keep(wallOfFace_[facei]);
        }
        for (const label i : rwfilInverse[celli])
        {
            keep(nMesh + i);
        }
        cw.setSize(k);
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::gatherWalls
(
    const List<stepCollisions::wallFace>& walls,
    const labelListList& cellWalls
)
{
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    {
        UOPstream os(Pstream::masterNo(), pBufs);
        os  << walls.size();
        for (const stepCollisions::wallFace& w : walls)
        {
            os  << w.centre << w.normal << w.points << w.law << w.patch;
        }
        os  << cellWalls;
    }
    pBufs.finishedSends();

    if (!Pstream::master())
    {
        return;
    }

    DynamicList<stepCollisions::wallFace> all;
    for (label proci = 0; proci < Pstream::nProcs(); ++proci)
    {
        UIPstream is(proci, pBufs);
        const label offset = all.size();
        const label n = readLabel(is);
        for (label i = 0; i < n; ++i)
        {
            stepCollisions::wallFace w;
            is  >> w.centre >> w.normal >> w.points >> w.law >> w.patch;
            all.append(w);
        }
        labelListList procCellWalls(is);
        for (labelList& cw : procCellWalls)
        {
            for (label& w : cw)
            {
                w += offset;
            }
        }
        stepCellWalls_[proci].transfer(procCellWalls);
    }
    stepWalls_.transfer(all);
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
    for (const vector& t : periods_.translations())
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

    // The old lists and the scheduler's storage first: the build's octrees
    // would meet them at the peak (the storage is allocated again in the
    // step)
    il_.clear();
    if (step_.valid())
    {
        step_->clearStorage();
    }
    il_.reset
    (
        new InteractionLists<parcelType>(mesh, range, false, cloud.U().name())
    );
    range_ = range;

    List<stepCollisions::wallFace> walls;
    labelListList cellWalls;
    localWalls(walls, cellWalls);

    // Only the referral of particles is used from here on, which reads ril,
    // cellMap and the cells to distribute. The cell-pair and wall-face
    // lists (tens of MB at 14 cells' range on a 40 000-cell mesh) would
    // stay for the run, and freeing one alone gives little back: the build
    // made them cell by cell, interleaved (the lists are this model's own,
    // not const)
    InteractionLists<parcelType>& il = il_();
    const_cast<labelListList&>(il.dil()).clear();
    const_cast<labelListList&>(il.dwfil()).clear();
    const_cast<labelListList&>(il.rwfil()).clear();
    const_cast<labelListList&>(il.rwfilInverse()).clear();
    const_cast<labelListList&>(il.rilInverse()).clear();
    const_cast<List<referredWallFace>&>(il.referredWallFaces()).clear();
#ifdef __GLIBC__
    // Give back the octrees' and those lists' memory (in many small blocks
    // that glibc would otherwise keep)
    malloc_trim(0);
#endif

    if (Pstream::parRun())
    {
        gatherWalls(walls, cellWalls);
    }
    else
    {
        stepWalls_.transfer(walls);
        stepCellWalls_[0].transfer(cellWalls);
    }

    // The runs of nearly one plane, where the step is run
    if (Pstream::master())
    {
        forAll(stepCellWalls_, proci)
        {
            labelListList& cellWalls = stepCellWalls_[proci];
            List<List<stepCollisions::wallPlane>>& planes =
                stepCellPlanes_[proci];
            planes.setSize(cellWalls.size());
            forAll(cellWalls, celli)
            {
                planes[celli] =
                    stepCollisions::groupWalls(stepWalls_, cellWalls[celli]);
            }
        }
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::markParticleIds()
{
    idMark_ = 0;
    idMark_[Pstream::myProcNo()] = particle::particleCount_;
    Pstream::gatherList(idMark_);
    Pstream::scatterList(idMark_);
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::undoInjectionMove(const scalar dt)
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
    for (parcelType& p : this->owner())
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
        if
        (
            !Pstream::parRun()
         && !cellOccupancyKept<CloudType>::kept(this->owner())
        )
        {
            return;
        }
        List<DynamicList<parcelType*>>& occupancy =
            this->owner().cellOccupancy();
        for (DynamicList<parcelType*>& cellParcels : occupancy)
        {
            cellParcels.clear();
        }
        for (parcelType& p : this->owner())
        {
            occupancy[p.cell()].append(&p);
        }
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::gather(const label nSpheres)
{
    CloudType& cloud = this->owner();
    const scalar dt = cloud.solution().trackTime();
    const label proci = Pstream::myProcNo();

    clearWithRoom(keysBefore_, cloud.size());
    input_.clear(nSpheres);

    // Walking the list's links makes each parcel's loads wait for the
    // previous one's: the parcels the previous step had at the same places
    // are asked of memory a few ahead (a prefetch of a parcel since freed
    // does no harm; what is read is the list's own)
    const label n = cloud.size();
    const label nKnown = min(parcels_.size(), n);
    parcels_.setSize(n);

    // Sized once and written in place: an append a list and parcel would
    // check and update each list's size
    input_.spheres.setSize(n);
    input_.keys.setSize(n);
    input_.xEnd.setSize(n);
    input_.procOf.setSize(n, proci);
    input_.cellOf.setSize(n);
    keysBefore_.setSize(n);

    // The mesh's entries of a parcel's position depend on each other
    // (face, its points' indices, the points): each asked for a few parcels
    // ahead of the one before, on the list's own parcels, found by walking
    // it ahead
    constexpr label ahead = 16;
    constexpr label faceAhead = 8;
    constexpr label pointsAhead = 4;
    const tetPositions::pass position(positions_);
    auto faceLead = cloud.begin();
    auto pointsLead = cloud.begin();
    for (label j = 0; j < faceAhead && faceLead != cloud.end(); ++j)
    {
        ++faceLead;
        if (j < pointsAhead)
        {
            ++pointsLead;
        }
    }
    compensatedSum mass;
    label k = 0;
    for (parcelType& p : cloud)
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
        if (faceLead != cloud.end())
        {
            position.prefetchFace(*faceLead);
            ++faceLead;
        }
        if (pointsLead != cloud.end())
        {
            position.prefetchPoints(*pointsLead);
            ++pointsLead;
        }
        parcels_[k] = &p;
        checkParcel(p);

        const point x(position(p));
        if (debug > 1 && x != p.position())
        {
            FatalErrorInFunction
                << "tetPositions gives " << x << " for the parcel at "
                << p.position() << exit(FatalError);
        }
        if (!std::isfinite(magSqr(x)) || !std::isfinite(magSqr(p.U())))
        {
            FatalErrorInFunction
                << "collisionModel cohesiveHardSphere of cloud " << cloud.name()
                << ": a parcel at " << x << " has velocity " << p.U()
                << " (the fluid or the forces upstream of the collisions"
                << " diverged)" << nl << exit(FatalError);
        }
        const labelPair key(p.origProc(), p.origId());

        const sphere s
        {
            p.mass(),
            0.5*p.d(),
            x - p.U()*dt,
            p.U(),
            p.angularMomentum()/p.momentOfInertia()
        };
        mass.add(s.m);
        input_.rMax = max(input_.rMax, s.r);
        input_.UMax = max(input_.UMax, mag(s.U));
        input_.spheres[k] = s;
        input_.keys[k] = key;
        input_.xEnd[k] = x;
        input_.cellOf[k] = p.cell();
        keysBefore_[k] = key;
        ++k;
    }
    input_.mass = mass.value();

    if (!Pstream::parRun())
    {
        if (handOff_)
        {
            unMirror
            (
                handOff_->keys(),
                handOff_->fractions(),
                handOff_->points(),
                handOff_->normals(),
                dt
            );
            handOff_->clearHits();
        }
        else
        {
            handedOff_ = boolList(input_.spheres.size(), false);
        }
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::referImages()
{
    // The particles cell by cell: cellOrder_[cellStart_[c] .. cellStart_[c+1])
    const label nCells = this->owner().mesh().nCells();
    cellStart_ = 0;
    cellStart_.setSize(nCells + 1, label(0));
    for (const label celli : input_.cellOf)
    {
        ++cellStart_[celli];
    }
    for (label celli = 1; celli <= nCells; ++celli)
    {
        cellStart_[celli] += cellStart_[celli - 1];
    }
    cellOrder_.setSize(input_.cellOf.size());
    forAllReverse(input_.cellOf, i)
    {
        cellOrder_[--cellStart_[input_.cellOf[i]]] = i;
    }

    // Every referred cell is one of this processor's seen through a cyclic
    // transform: its particles' images follow from the lists alone, with
    // no copies of the particles
    const globalIndexAndTransform& transforms =
        this->owner().mesh().globalData().globalTransforms();
    for (const labelPair& ciat : il_->cellIndexAndTransformToDistribute())
    {
        const label celli = transforms.index(ciat);
        const vector shift
        (
            -transforms.transform(transforms.transformIndex(ciat)).t()
        );
        for (label k = cellStart_[celli]; k < cellStart_[celli + 1]; ++k)
        {
            input_.images.append(stepCollisions::image{cellOrder_[k], shift});
        }
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::referParticles()
{
    CloudType& cloud = this->owner();
    const globalIndexAndTransform& transforms =
        cloud.mesh().globalData().globalTransforms();

    // This processor's particles that InteractionLists sends anywhere
    boolList sent(cloud.mesh().nCells(), false);
    for (const labelPair& ciat : il_->cellIndexAndTransformToDistribute())
    {
        sent[transforms.index(ciat)] = true;
    }
    exported_.clear();
    forAll(input_.cellOf, i)
    {
        if (sent[input_.cellOf[i]])
        {
            exported_.append(i);
        }
    }

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    const label startOfRequests = Pstream::nRequests();
    il_->sendReferredData(cloud.cellOccupancy(), pBufs);
    il_->receiveReferredData(pBufs, startOfRequests);

    seenKeys_.clear();
    seenAt_.clear();
    for (const IDLList<parcelType>& refCell : il_->referredParticles())
    {
        for (const parcelType& q : refCell)
        {
            seenKeys_.append(labelPair(q.origProc(), q.origId()));
            seenAt_.append(q.position());
        }
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::gatherSpheres
(
    const label nSpheres
)
{
    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    {
        UOPstream os(Pstream::masterNo(), pBufs);
        writeSpheres(os, input_.spheres);
        os  << input_.keys << input_.xEnd << input_.cellOf << exported_
            << seenKeys_ << seenAt_;
        if (handOff_)
        {
            os  << handOff_->keys() << handOff_->fractions()
                << handOff_->points() << handOff_->normals();
            handOff_->clearHits();
        }
        else
        {
            os  << List<labelPair>() << scalarList() << pointField()
                << vectorField();
        }
    }
    pBufs.finishedSends();

    if (!Pstream::master())
    {
        return;
    }

    const label nProcs = Pstream::nProcs();
    input_.clear(nSpheres);
    input_.offsets.setSize(nProcs + 1);

    // A referred particle is one that some processor exported, seen either
    // directly (across a processor patch) or as a periodic image
    typedef HashTable<label, labelPair, labelPair::Hash<>> keyTable;
    keyTable exportedIndex;
    List<List<labelPair>> seenKeys(nProcs);
    List<List<point>> seenAt(nProcs);
    DynamicList<labelPair> hitKeys;
    DynamicList<scalar> hitFractions;
    DynamicList<point> hitPoints;
    DynamicList<vector> hitNormals;

    for (label proci = 0; proci < nProcs; ++proci)
    {
        UIPstream is(proci, pBufs);
        const label offset = input_.spheres.size();
        input_.offsets[proci] = offset;

        readSpheres(is, input_.spheres);
        const List<labelPair> keys(is);
        const List<point> xEnd(is);
        const labelList cellOf(is);
        const labelList exported(is);
        is  >> seenKeys[proci] >> seenAt[proci];
        hitKeys.append(List<labelPair>(is));
        hitFractions.append(scalarList(is));
        hitPoints.append(pointField(is));
        hitNormals.append(vectorField(is));

        input_.keys.append(keys);
        input_.xEnd.append(xEnd);
        input_.cellOf.append(cellOf);
        input_.procOf.resize(input_.spheres.size(), proci);
        for (const label i : exported)
        {
            exportedIndex.set(keys[i], offset + i);
        }
    }
    input_.offsets[nProcs] = input_.spheres.size();

    unMirror
    (
        hitKeys,
        hitFractions,
        hitPoints,
        hitNormals,
        this->owner().solution().trackTime()
    );

    const List<vector>& translations = periods_.translations();
    HashSet<labelPair, labelPair::Hash<>> imaged;
    forAll(seenKeys, proci)
    {
        forAll(seenKeys[proci], k)
        {
            const label i = exportedIndex.lookup(seenKeys[proci][k], -1);
            if (i < 0)
            {
                FatalErrorInFunction
                    << "Particle " << seenKeys[proci][k] << " referred to"
                    << " processor " << proci << " was sent by none"
                    << exit(FatalError);
            }

            // The period the copy is seen across, none for a direct one
            const vector shift(seenAt[proci][k] - input_.xEnd[i]);
            label nearest = -1;
            scalar distance = mag(shift);
            forAll(translations, t)
            {
                const scalar d = mag(shift - translations[t]);
                if (d < distance)
                {
                    nearest = t;
                    distance = d;
                }
            }
            if (nearest < 0)
            {
                continue;
            }
            if (distance > 1e-6*mag(translations[nearest]))
            {
                FatalErrorInFunction
                    << "Particle " << seenKeys[proci][k] << " referred to"
                    << " processor " << proci << " at "
                    << seenAt[proci][k] << " is no periodic image of its"
                    << " position " << input_.xEnd[i] << exit(FatalError);
            }
            if (imaged.insert(labelPair(i, nearest)))
            {
                input_.images.append
                (
                    stepCollisions::image{i, translations[nearest]}
                );
            }
        }
    }
}


template<class CloudType>
Foam::stepCollisions::counts
Foam::CohesiveHardSphere<CloudType>::runStep(const scalar dt)
{
    stepCollisions& step = *step_;
    step.run
    (
        dt,
        input_.spheres,
        input_.keys,
        input_.images,
        deposits_,
        depositPatch_
    );

    newDeposits_.clear();
    newDepositPatch_.clear();
    newDepositTime_.clear();
    for (label d = step.nGivenDeposits(); d < step.deposits().size(); ++d)
    {
        newDeposits_.append(step.deposits()[d]);
        newDepositPatch_.append(step.depositPatches()[d]);
        newDepositTime_.append(step.depositTime(d));
    }

    for (stepOutcome& o : outcomes_)
    {
        o.clear();
    }

    mergedKeys_.clear();
    const label nGiven = input_.xEnd.size();
    for (label i = 0; i < nGiven; ++i)
    {
        const label proci = input_.procOf[i];
        stepOutcome& o = outcomes_[proci];
        const label local = i - input_.offsets[proci];

        if (!step.alive(i))
        {
            o.removed.append(local);
            mergedKeys_.append(step.key(i));
        }
        else if (step.changed(i) || handedOff_[i])
        {
            const sphere s(step.final(i));
            o.moved.append(local);
            o.U.append(s.U);
            o.omega.append(s.omega);
            o.displacement.append(s.x - input_.xEnd[i]);
        }
    }

    // Each agglomerate goes in at its parent of the smallest key
    for (label k = nGiven; k < step.size(); ++k)
    {
        if (step.alive(k))
        {
            const sphere s(step.final(k));
            const stepCollisions::image o(step.origin(k));
            const label proci = input_.procOf[o.index];
            stepOutcome& out = outcomes_[proci];
            out.agglomerates.append(s);
            out.parent.append(o.index - input_.offsets[proci]);
            out.toCentre.append(s.x - (input_.xEnd[o.index] + o.shift));
        }
    }

    step.recycle(input_.spheres, input_.keys);

    return step.stepCounts();
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::scatterOutcomes()
{
    addProfiling(scatter, "cohesiveHardSphere::scatter");

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    if (Pstream::master())
    {
        forAll(outcomes_, proci)
        {
            const stepOutcome& o = outcomes_[proci];
            UOPstream os(proci, pBufs);
            os  << o.removed << o.moved << o.U << o.omega << o.displacement;
            writeSpheres(os, o.agglomerates);
            os  << o.parent << o.toCentre;
        }
    }
    pBufs.finishedSends();

    stepOutcome& o = outcomes_[Pstream::myProcNo()];
    o.clear();
    UIPstream is(Pstream::masterNo(), pBufs);
    is  >> o.removed >> o.moved >> o.U >> o.omega >> o.displacement;
    readSpheres(is, o.agglomerates);
    is  >> o.parent >> o.toCentre;
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::apply(const stepOutcome& o)
{
    addProfiling(apply, "cohesiveHardSphere::apply");

    CloudType& cloud = this->owner();

    forAll(o.moved, k)
    {
        parcelType& p = *parcels_[o.moved[k]];
        p.U() = o.U[k];
        p.angularMomentum() = p.momentOfInertia()*o.omega[k];
        mover_.add(p, o.displacement[k]);
    }

    injectedKeys_.clear();
    injectedMass_.clear();
    removedMass_.clear();
    DynamicList<parcelType*> agglomerates;
    forAll(o.agglomerates, k)
    {
        parcelType& p = injector_.inject
        (
            o.agglomerates[k],
            *parcels_[o.parent[k]],
            o.toCentre[k]
        );
        agglomerates.append(&p);
        injectedKeys_.append(labelPair(p.origProc(), p.origId()));
        injectedMass_.append(p.mass());
    }

    // The occupancy, if the cloud keeps one, holds no removed parcel and
    // every new one (as after the cloud's own injection, moved parcels
    // keep their old cells until the cloud rebuilds it); parcels that
    // leave for another processor make a decomposed run rebuild it
    const bool occupied = cellOccupancyKept<CloudType>::kept(cloud);
    for (const label i : o.removed)
    {
        parcelType& p = *parcels_[i];
        if (occupied)
        {
            DynamicList<parcelType*>& cellParcels =
                cloud.cellOccupancy()[p.cell()];
            const label k = cellParcels.find(&p);
            cellParcels[k] = cellParcels.last();
            cellParcels.remove();
        }
        removedMass_.append(p.mass());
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
        List<DynamicList<parcelType*>>& occupancy = cloud.cellOccupancy();
        for (DynamicList<parcelType*>& cellParcels : occupancy)
        {
            cellParcels.clear();
        }
        for (parcelType& p : cloud)
        {
            occupancy[p.cell()].append(&p);
        }
    }
    else if (occupied)
    {
        for (parcelType* pPtr : agglomerates)
        {
            cloud.cellOccupancy()[pPtr->cell()].append(pPtr);
        }
    }
}


template<class CloudType>
Foam::labelList
Foam::CohesiveHardSphere<CloudType>::depositingPatches() const
{
    DynamicList<label> patches;
    forAll(patchLaw_, patchi)
    {
        const label lawi = patchLaw_[patchi];
        if (lawi >= 0 && wallLaws_[lawi].deposition())
        {
            patches.append(patchi);
        }
    }
    return labelList(patches);
}


template<class CloudType>
Foam::labelList
Foam::CohesiveHardSphere<CloudType>::wallPatches() const
{
    DynamicList<label> walls;
    for (const polyPatch& patch : this->owner().mesh().boundaryMesh())
    {
        if (isA<wallPolyPatch>(patch))
        {
            walls.append(patch.index());
        }
    }
    return labelList(walls);
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::addDeposits(const scalar dt)
{
    if (Pstream::parRun())
    {
        List<sphere> spheres(newDeposits_);
        labelList patches(newDepositPatch_);
        scalarList times(newDepositTime_);
        scalarList data(5*spheres.size());
        forAll(spheres, d)
        {
            data[5*d] = spheres[d].m;
            data[5*d + 1] = spheres[d].r;
            for (direction c = 0; c < 3; ++c)
            {
                data[5*d + 2 + c] = spheres[d].x[c];
            }
        }
        Pstream::scatter(data);
        Pstream::scatter(patches);
        Pstream::scatter(times);
        newDeposits_.clear();
        for (label k = 0; k < data.size(); k += 5)
        {
            newDeposits_.append
            (
                sphere
                {
                    data[k],
                    data[k + 1],
                    vector(data[k + 2], data[k + 3], data[k + 4]),
                    Zero,
                    Zero
                }
            );
        }
        newDepositPatch_ = patches;
        newDepositTime_ = times;
    }

    const polyBoundaryMesh& patches = this->owner().mesh().boundaryMesh();
    const scalar t0 = this->owner().db().time().value() - dt;
    forAll(newDeposits_, d)
    {
        const sphere& s = newDeposits_[d];
        const label patchi = newDepositPatch_[d];
        deposits_.append(s);
        depositPatch_.append(patchi);
        ++patchDepositions_[patchi];
        patchDepositedMass_[patchi] += s.m;
        if (depositsFile_.valid())
        {
            depositsFile_()
                << t0 + newDepositTime_[d] << tab << patches[patchi].name()
                << tab << s.x.x() << tab << s.x.y() << tab << s.x.z() << tab
                << 2*s.r << nl;
        }
    }
    if (depositsFile_.valid() && newDeposits_.size())
    {
        depositsFile_().flush();
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::readDeposits()
{
    List<vector> x;
    scalarList d;
    scalarList m;
    wordList patchNames;
    this->getModelProperty("depositPositions", x);
    this->getModelProperty("depositDiameters", d);
    this->getModelProperty("depositMasses", m);
    this->getModelProperty("depositPatches", patchNames);
    this->getModelProperty("patchDepositions", patchDepositions_);
    this->getModelProperty("patchDepositedMass", patchDepositedMass_);

    const polyBoundaryMesh& patches = this->owner().mesh().boundaryMesh();
    forAll(x, k)
    {
        deposits_.append(sphere{m[k], 0.5*d[k], x[k], Zero, Zero});
        depositPatch_.append(patches.findPatchID(patchNames[k]));
    }
    patchDepositions_.resize(patches.size(), label(0));
    patchDepositedMass_.resize(patches.size(), scalar(0));
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::checkBooks
(
    const label nBefore,
    const scalar massBefore,
    const label agglomerations,
    const label depositions,
    const scalar depositedMass
)
{
    const CloudType& cloud = this->owner();
    const label nAfter = returnReduce(cloud.size(), sumOp<label>());
    auto sum = [](const UList<scalar>& masses)
    {
        compensatedSum local;
        for (const scalar m : masses)
        {
            local.add(m);
        }
        return returnReduce(local.value(), sumOp<scalar>());
    };
    const scalar massAfter =
        (massBefore - sum(removedMass_)) + sum(injectedMass_);

    // In flight and deposited: the mass of the step's start
    if
    (
        nAfter == nBefore - agglomerations - depositions
     && mag(massAfter + depositedMass - massBefore) <= 1e-12*massBefore
    )
    {
        return;
    }

    // Which particles: those before, less those the step merged, and those
    // injected, against those after, over all processors
    const label nProcs = Pstream::nProcs();
    const label proci = Pstream::myProcNo();
    List<List<labelPair>> before(nProcs), injected(nProcs), after(nProcs);
    before[proci] = keysBefore_;
    injected[proci] = injectedKeys_;
    for (const parcelType& p : cloud)
    {
        after[proci].append(labelPair(p.origProc(), p.origId()));
    }
    for (List<List<labelPair>>* keys : {&before, &injected, &after})
    {
        Pstream::gatherList(*keys);
    }

    const Time& time = cloud.db().time();
    OStringStream msg;
    msg << "collisionModel cohesiveHardSphere of cloud " << cloud.name()
        << ": the books of step " << time.timeIndex() << " (time "
        << time.timeName() << ") do not hold: " << nBefore
        << " parcels before, " << agglomerations << " agglomerations, "
        << depositions << " depositions, " << nAfter
        << " parcels after (expected "
        << nBefore - agglomerations - depositions << "); mass " << massBefore
        << " kg before, " << massAfter << " kg after and " << depositedMass
        << " kg deposited.";
    if (Pstream::master())
    {
        typedef HashTable<label, labelPair, labelPair::Hash<>> keyCount;
        keyCount expected;
        keyCount found;
        keyCount from;
        forAll(before, i)
        {
            for (const labelPair& k : before[i])
            {
                ++expected(k);
                from.set(k, i);
            }
            for (const labelPair& k : injected[i])
            {
                ++expected(k);
                from.set(k, i);
            }
            for (const labelPair& k : after[i])
            {
                ++found(k);
            }
        }
        for (const labelPair& k : mergedKeys_)
        {
            --expected(k);
        }

        msg << nl << "Parcels per processor, before -> after:";
        forAll(before, i)
        {
            msg << ' ' << before[i].size() << " -> " << after[i].size();
        }
        msg << nl << "Particles (origProc origId) missing, with the processor"
            << " that held them:";
        forAllConstIters(expected, iter)
        {
            if (found.lookup(iter.key(), 0) < iter.val())
            {
                msg << ' ' << iter.key() << " on " << from[iter.key()];
            }
        }
        msg << nl << "Particles present more often than the step leaves"
            << " them (merged, or duplicated), on processors:";
        forAllConstIters(found, iter)
        {
            if (iter.val() > expected.lookup(iter.key(), 0))
            {
                msg << ' ' << iter.key() << " on";
                forAll(after, i)
                {
                    if (after[i].found(iter.key()))
                    {
                        msg << ' ' << i;
                    }
                }
            }
        }
    }

    // Every processor stops with the master's account
    string message(msg.str());
    Pstream::scatter(message);
    FatalErrorInFunction
        << message.c_str() << nl << exit(FatalError);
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
    wallCaptures_ += step.wallCaptures;
    forAllConstIters(step.patchWallCollisions, iter)
    {
        patchWallCollisions_[iter.key()] += iter.val();
    }

    const label nParcels = returnReduce(this->owner().size(), sumOp<label>());

    Info<< "    cohesiveHardSphere: " << step.collisions << " collisions ("
        << step.bounces << " bounces, " << step.agglomerations
        << " agglomerations, " << step.repeats << " repeats), "
        << step.wallCollisions << " wall collisions (" << step.wallCaptures
        << " captured, " << step.wallRepeats << " repeats); cumulative "
        << collisions_ << " collisions, " << agglomerations_
        << " agglomerations, " << wallCollisions_ << " wall collisions, "
        << wallCaptures_ << " wall captures" << endl;

    if (depositingPatches().size() || step.depositCollisions)
    {
        Info<< "    cohesiveHardSphere: " << step.depositions
            << " depositions (" << step.depositedMass << " kg), "
            << step.depositCollisions << " collisions with deposits; "
            << deposits_.size() << " deposits" << endl;
    }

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
            << repeats_ << tab << wallCollisions_ << tab << nParcels << tab
            << wallCaptures_;
        for (const label patchi : depositingPatches())
        {
            os  << tab << patchDepositions_[patchi] << tab
                << patchDepositedMass_[patchi];
        }
        for (const label patchi : wallPatches())
        {
            os  << tab << patchWallCollisions_[patchi];
        }
        os  << endl;
    }

    if (this->writeTime())
    {
        this->setModelProperty("collisions", collisions_);
        this->setModelProperty("bounces", bounces_);
        this->setModelProperty("agglomerations", agglomerations_);
        this->setModelProperty("repeats", repeats_);
        this->setModelProperty("wallCollisions", wallCollisions_);
        this->setModelProperty("wallCaptures", wallCaptures_);
        this->setModelProperty("patchWallCollisions", patchWallCollisions_);
        if (depositingPatches().size())
        {
            List<vector> x(deposits_.size());
            scalarList d(deposits_.size());
            scalarList m(deposits_.size());
            wordList patchNames(deposits_.size());
            const polyBoundaryMesh& patches =
                this->owner().mesh().boundaryMesh();
            forAll(deposits_, k)
            {
                x[k] = deposits_[k].x;
                d[k] = 2*deposits_[k].r;
                m[k] = deposits_[k].m;
                patchNames[k] = patches[depositPatch_[k]].name();
            }
            this->setModelProperty("depositPositions", x);
            this->setModelProperty("depositDiameters", d);
            this->setModelProperty("depositMasses", m);
            this->setModelProperty("depositPatches", patchNames);
            this->setModelProperty("patchDepositions", patchDepositions_);
            this->setModelProperty("patchDepositedMass", patchDepositedMass_);
        }
        if (deviates_.valid())
        {
            // The master drew them
            label draws = deviates_->count();
            Pstream::scatter(draws);
            this->setModelProperty("roughnessDraws", draws);
        }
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
    wallLaws_(),
    patchLaw_(),
    handOff_(nullptr),
    handedOff_(),
    mover_(owner),
    injector_(owner, mover_),
    periods_(owner.mesh()),
    positions_(owner.mesh()),
    il_(),
    range_(0),
    meshWalls_(),
    wallOfFace_(),
    stepWalls_(),
    stepCellWalls_(Pstream::nProcs()),
    stepCellPlanes_(Pstream::nProcs()),
    parcels_(),
    keysBefore_(),
    input_(),
    seenKeys_(),
    seenAt_(),
    exported_(),
    cellStart_(),
    cellOrder_(),
    wallSource_
    (
        new cellWallFaces(stepWalls_, stepCellWalls_, stepCellPlanes_, input_)
    ),
    step_(),
    outcomes_(Pstream::nProcs()),
    mergedKeys_(),
    injectedKeys_(),
    idMark_(Pstream::nProcs(), 0),
    collisions_(0),
    bounces_(0),
    agglomerations_(0),
    repeats_(0),
    wallCollisions_(0),
    wallCaptures_(0),
    file_
    (
        owner.mesh(),
        fileName(owner.name())/typeName,
        "collisions",
        this->coeffDict()
    ),
    scene_(owner, law_)
{
    checkCase();

    // Counts of the run this one continues
    this->getModelProperty("collisions", collisions_);
    this->getModelProperty("bounces", bounces_);
    this->getModelProperty("agglomerations", agglomerations_);
    this->getModelProperty("repeats", repeats_);
    this->getModelProperty("wallCollisions", wallCollisions_);
    this->getModelProperty("wallCaptures", wallCaptures_);
    this->getModelProperty("patchWallCollisions", patchWallCollisions_);
    patchWallCollisions_.resize(owner.mesh().boundaryMesh().size(), label(0));

    readWalls();
    readDeposits();
    collectMeshWalls();
    step_.reset
    (
        new stepCollisions(law_, *wallSource_, wallLaws_, deviates_.get())
    );

    // Before the cloud reads its parcels: a restart's counter, read with
    // the cloud's uniform properties, or zero
    markParticleIds();

    if (Pstream::parRun())
    {
        Info<< "    cohesiveHardSphere: decomposed in " << Pstream::nProcs()
            << ": the master collides the whole cloud, each processor tracks"
            << " its own" << endl;
    }

    if (Pstream::master())
    {
        OFstream& os = file_.file();
        file_.writeHeader(os, "cohesiveHardSphere collisions, cumulative");
        file_.writeCommented(os, "Time");
        for
        (
            const char* column
          : {"collisions", "bounces", "agglomerations", "repeats",
             "wallCollisions", "parcels", "wallCaptures"}
        )
        {
            os  << tab << column;
        }
        for (const label patchi : depositingPatches())
        {
            const word& name = owner.mesh().boundaryMesh()[patchi].name();
            os  << tab << name << "Depositions" << tab
                << name << "DepositedMass";
        }
        for (const label patchi : wallPatches())
        {
            os  << tab << owner.mesh().boundaryMesh()[patchi].name()
                << "WallCollisions";
        }
        os  << endl;

        if (depositingPatches().size())
        {
            depositsFile_.reset
            (
                new OFstream(file_.file().name().path()/"deposits.dat")
            );
            depositsFile_()
                << "# Deposits of cloud " << owner.name()
                << " as they were fixed" << nl
                << "# time\tpatch\tx\ty\tz\td" << nl;
        }
    }

    if (debug > 1)
    {
        Info<< "cohesiveHardSphere: debug 2: every gathered position is"
            << " compared with particle::position()" << endl;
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
    handOff_(nullptr),
    mover_(const_cast<CloudType&>(cm.owner())),
    injector_(const_cast<CloudType&>(cm.owner()), mover_),
    periods_(cm.periods_),
    positions_(cm.owner().mesh()),
    file_(cm.file_),
    scene_(cm.owner(), law_)
{
    NotImplemented;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::updateInteractionLists
(
    scalar rMax,
    scalar UMax,
    const scalar dt
)
{
    // Reach within the step: contact plus both particles' paths, doubled
    // for paths changed by collisions; the same on every processor
    reduce(rMax, maxOp<scalar>());
    reduce(UMax, maxOp<scalar>());
    const scalar range = 2*rMax + 4*UMax*dt;
    if (rMax > 0 && (!il_.valid() || range > range_))
    {
        // Particles pick up the fluid's speed: allow for it at once rather
        // than rebuild as they do. Headroom, so that the lists are not
        // rebuilt every few steps: half as much again on the radii (they
        // grow as particles agglomerate) and on the particles' paths beyond
        // the fluid's, a fifth on the paths the fluid's speed bounds (what
        // the drag gives the particles; the cell pairs InteractionLists
        // builds grow as the square of the range in a plane)
        const scalar UFluid =
            gMax(mag(this->owner().U())().primitiveField());
        const scalar paths = 4*UMax*dt;
        const scalar fluidPaths = 4*UFluid*dt;
        buildInteractionLists
        (
            1.5*2*rMax + 1.2*max(paths, fluidPaths)
          + 0.3*max(paths - fluidPaths, scalar(0))
        );
    }
}


template<class CloudType>
typename Foam::CohesiveHardSphere<CloudType>::books
Foam::CohesiveHardSphere<CloudType>::gatherPhase(const scalar dt)
{
    addProfiling(gather, "cohesiveHardSphere::gather");

    undoInjectionMove(dt);
    CloudType& cloud = this->owner();

    // The first lists before the spheres are gathered: InteractionLists'
    // build holds octrees of every cell for a while (a non-finite velocity
    // is left to gather() to report)
    if (!il_.valid())
    {
        scalar rMax = 0;
        scalar UMax = 0;
        for (const parcelType& p : cloud)
        {
            rMax = max(rMax, 0.5*p.d());
            const scalar magU = mag(p.U());
            if (std::isfinite(magU))
            {
                UMax = max(UMax, magU);
            }
        }
        updateInteractionLists(rMax, UMax, dt);
    }

    // The books before the step, from the spheres gathered (each parcel is
    // one particle of the parcel's mass)
    const label nParcels = returnReduce(cloud.size(), sumOp<label>());
    gather(Pstream::master() ? nParcels : cloud.size());
    const books before
    {
        nParcels,
        returnReduce(input_.mass, sumOp<scalar>())
    };
    scene_.begin(before.parcels, dt);

    return before;
}


template<class CloudType>
bool Foam::CohesiveHardSphere<CloudType>::referPhase
(
    const scalar dt,
    const label nParcels
)
{
    addProfiling(refer, "cohesiveHardSphere::refer");

    updateInteractionLists(input_.rMax, input_.UMax, dt);

    if (!il_.valid())
    {
        // No particle on any processor
        return false;
    }

    if (Pstream::parRun())
    {
        referParticles();
        gatherSpheres(nParcels);
    }
    else
    {
        if (il_->ril().size())
        {
            referImages();
        }
        input_.offsets = labelList({0, input_.spheres.size()});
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
        return runStep(dt);
    }
    return stepCollisions::counts();
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::countersPhase
(
    stepCollisions::counts& counts,
    const books& before,
    const scalar dt
)
{
    addProfiling(counters, "cohesiveHardSphere::counters");

    for
    (
        label* count
      : {&counts.collisions, &counts.bounces, &counts.agglomerations,
         &counts.repeats, &counts.wallCollisions, &counts.wallCaptures,
         &counts.wallRepeats, &counts.overlapping, &counts.capped}
    )
    {
        reduce(*count, sumOp<label>());
    }

    reduce(counts.approachSpeed, sumOp<scalar>());
    Pstream::mapCombineGather(counts.patchWallCollisions, plusEqOp<label>());
    Pstream::mapCombineScatter(counts.patchWallCollisions);

    addDeposits(dt);
    reduce(counts.depositions, sumOp<label>());
    reduce(counts.depositCollisions, sumOp<label>());
    reduce(counts.depositedMass, sumOp<scalar>());

    checkBooks
    (
        before.parcels,
        before.mass,
        counts.agglomerations,
        counts.depositions,
        counts.depositedMass
    );
    writeCounts(counts);
    markParticleIds();

    scene_.step(counts, before.parcels, dt);
    const Time& time = this->owner().db().time();
    const bool atEnd =
        time.value() > time.endTime().value() - 0.5*time.deltaTValue();
    if (this->writeTime() || atEnd)
    {
        scene_.write
        (
            Pstream::master() ? file_.file().name().path()/"scene" : fileName(),
            atEnd
        );
    }
}


template<class CloudType>
void Foam::CohesiveHardSphere<CloudType>::collide()
{
    // The phases are OpenFOAM profiling's cohesiveHardSphere::<phase>
    const scalar dt = this->owner().solution().trackTime();

    const books before = gatherPhase(dt);

    stepCollisions::counts counts;
    if (referPhase(dt, before.parcels))
    {
        counts = eventsPhase(dt);
        if (Pstream::parRun())
        {
            scatterOutcomes();
        }
        apply(outcomes_[Pstream::myProcNo()]);
    }

    countersPhase(counts, before, dt);
}


// ************************************************************************* //
