/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "WallFaces.H"
#include "meshWallFaces.H"
#include "PstreamBuffers.H"
#include "clearWithRoom.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::boolList Foam::WallFaces<CloudType>::lawPatches
(
    const polyMesh& mesh,
    const labelList& patchLaw
)
{
    // The patches every processor has (its processor patches come after)
    boolList tracked(mesh.boundaryMesh().nNonProcessor());
    forAll(tracked, patchi)
    {
        tracked[patchi] = patchLaw[patchi] >= 0;
    }
    return tracked;
}


template<class CloudType>
void Foam::WallFaces<CloudType>::collectMeshWalls()
{
    DynamicList<stepCollisions::wallFace> walls;
    for (const label facei : meshWallFaces(mesh_))
    {
        const label patchi = mesh_.boundaryMesh().whichPatch(facei);
        wallOfFace_.insert(facei, walls.size());
        walls.append
        (
            stepCollisions::wallFace
            {
                mesh_.faceCentres()[facei],
                mesh_.faceAreas()[facei]/mag(mesh_.faceAreas()[facei]),
                mesh_.faces()[facei].points(mesh_.points()),
                patchLaw_[patchi],
                patchi
            }
        );
    }
    meshWalls_.transfer(walls);
}


template<class CloudType>
void Foam::WallFaces<CloudType>::gather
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
        cellWalls_[proci].transfer(procCellWalls);
    }
    walls_.transfer(all);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::WallFaces<CloudType>::WallFaces
(
    const polyMesh& mesh,
    const labelList& patchLaw,
    const stepSpheres& spheres
)
:
    mesh_(mesh),
    patchLaw_(patchLaw),
    spheres_(spheres),
    meshWalls_(),
    wallOfFace_(),
    walls_(),
    cellWalls_(Pstream::nProcs()),
    cellPlanes_(Pstream::nProcs()),
    near_(),
    motion_(mesh, lawPatches(mesh, patchLaw))
{
    collectMeshWalls();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::WallFaces<CloudType>::local
(
    const InteractionLists<parcelType>& il,
    const scalar range,
    List<stepCollisions::wallFace>& walls,
    labelListList& cellWalls
) const
{
    const List<referredWallFace>& referred = il.referredWallFaces();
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
    const scalar reach = 0.5*range;
    List<boundBox> wallBb(walls.size());
    forAll(walls, w)
    {
        wallBb[w] = boundBox(walls[w].points, false);
    }

    const labelListList& dwfil = il.dwfil();
    const labelListList& rwfilInverse = il.rwfilInverse();
    cellWalls.setSize(dwfil.size());
    forAll(dwfil, celli)
    {
        boundBox cellBb;
        for (const label facei : mesh_.cells()[celli])
        {
            for (const label pointi : mesh_.faces()[facei])
            {
                cellBb.add(mesh_.points()[pointi]);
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
void Foam::WallFaces<CloudType>::distribute
(
    List<stepCollisions::wallFace>& walls,
    labelListList& cellWalls
)
{
    if (Pstream::parRun())
    {
        gather(walls, cellWalls);
    }
    else
    {
        walls_.transfer(walls);
        cellWalls_[0].transfer(cellWalls);
    }

    // The runs of nearly one plane, where the step is run
    if (Pstream::master())
    {
        forAll(cellWalls_, proci)
        {
            labelListList& procCellWalls = cellWalls_[proci];
            List<List<stepCollisions::wallPlane>>& planes = cellPlanes_[proci];
            planes.setSize(procCellWalls.size());
            forAll(procCellWalls, celli)
            {
                planes[celli] =
                    stepWalls::groupWalls(walls_, procCellWalls[celli]);
            }
        }
    }
}


template<class CloudType>
const Foam::labelUList& Foam::WallFaces<CloudType>::nearWalls
(
    const label n
) const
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


template<class CloudType>
void Foam::WallFaces<CloudType>::updateVelocities
(
    const volVectorField& U,
    const labelUList& depositingPatches
)
{
    if (mesh_.moving())
    {
        FatalErrorInFunction
            << "The mesh " << mesh_.name() << " moves: collisionModel"
            << " cohesiveHardSphere takes its wall faces where they start,"
            << " and does not follow a moving mesh. Run it on a static mesh"
            << " (a wall may slide in place: give its patch the wall's"
            << " velocity, as movingWallVelocity or fixedValue)" << nl
            << exit(FatalError);
    }

    motion_.update(U);

    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    for (const label patchi : depositingPatches)
    {
        if (motion_.moves(patchi))
        {
            FatalErrorInFunction
                << "The wall of patch " << patches[patchi].name()
                << " moves (" << motion_.velocity(patchi) << " m/s, spinning"
                << " at " << motion_.spin(patchi) << " rad/s; " << U.name()
                << " on it) and deposits: a deposit is held where it"
                << " touched, and would not move with the wall. Set"
                << " deposition off for it (walls { patches { "
                << patches[patchi].name() << " { deposition off; } } })"
                << nl << exit(FatalError);
        }
    }
}


// ************************************************************************* //
