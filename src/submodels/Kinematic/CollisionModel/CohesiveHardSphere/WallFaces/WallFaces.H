/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::WallFaces

Description
    The wall faces that the step's spheres may touch, as the scheduler asks
    for them (a stepCollisions::wallSource): each sphere's are those in
    range of its cell, on its own processor's mesh or referred by
    InteractionLists from beyond cyclic and processor patches (in the
    sphere's frame), with their runs of nearly one plane.

    A decomposed run gathers every processor's faces on the master, where
    the step's events are run.

    A wall with a law may move in place, as a belt, a lid, a turntable or a
    rotating drum does on a static mesh: its surface's velocity at the
    contact point is its patch's rigid motion (rigidWallMotion, from the
    carrier's U on it where that is a fixed value), along the face's plane,
    taken at every step; a depositing patch that moves stops the run, as
    does a mesh that moves: the faces are taken where they start.

SourceFiles
    WallFaces.C

See also
    Foam::stepCollisions
    Foam::ReferralRange

\*---------------------------------------------------------------------------*/

#ifndef WallFaces_H
#define WallFaces_H

#include "stepCollisions.H"
#include "stepSpheres.H"
#include "InteractionLists.H"
#include "volFields.H"
#include "rigidWallMotion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class WallFaces Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class WallFaces
:
    public stepCollisions::wallSource
{
    typedef typename CloudType::parcelType parcelType;


    // Private data

        //- The mesh
        const polyMesh& mesh_;

        //- The law of each patch
        const labelList& patchLaw_;

        //- The step's spheres, whose processor and cell name their faces
        const stepSpheres& spheres_;

        //- Wall faces of this processor's mesh, and the index in it of a
        //  wall face of the mesh
        List<stepCollisions::wallFace> meshWalls_;
        Map<label> wallOfFace_;

        //- The faces the step's spheres may touch, those in range of each
        //  cell of each processor (indices into walls_), and their runs of
        //  nearly one plane
        List<stepCollisions::wallFace> walls_;
        List<labelListList> cellWalls_;
        List<List<List<stepCollisions::wallPlane>>> cellPlanes_;

        //- The spheres near a wall, asked for once a step
        mutable DynamicList<label> near_;

        //- Each patch's motion (at rest for a patch without a law), the
        //  same on every processor
        rigidWallMotion motion_;


    // Private Member Functions

        //- The wall faces of the mesh
        void collectMeshWalls();

        //- Gather every processor's faces on the master
        void gather
        (
            const List<stepCollisions::wallFace>& walls,
            const labelListList& cellWalls
        );

        //- The patches with a law, of those every processor has
        static boolList lawPatches
        (
            const polyMesh& mesh,
            const labelList& patchLaw
        );

        const labelList& cellWallsOf(const label i) const
        {
            return cellWalls_[spheres_.procOf[i]][spheres_.cellOf[i]];
        }


public:

    // Constructors

        //- Construct for the mesh, the law of each patch and the step's
        //  spheres
        WallFaces
        (
            const polyMesh& mesh,
            const labelList& patchLaw,
            const stepSpheres& spheres
        );

        //- No copy construct
        WallFaces(const WallFaces&) = delete;


    // Member Functions

        //- The wall faces in range of this processor's cells from freshly
        //  built lists of the range: its own and those the lists refer
        //  (beyond cyclic and processor patches, in this processor's frame)
        void local
        (
            const InteractionLists<parcelType>& il,
            const scalar range,
            List<stepCollisions::wallFace>& walls,
            labelListList& cellWalls
        ) const;

        //- Take this processor's faces (from local()) where the step is
        //  run, and find their runs of nearly one plane
        void distribute
        (
            List<stepCollisions::wallFace>& walls,
            labelListList& cellWalls
        );

        //- At a step's start, every processor: the motion of each wall
        //  patch with a law from the carrier's U on it (a rigid motion, or
        //  stop); a moving mesh, or a depositing patch that moves, stops
        void updateVelocities
        (
            const volVectorField& U,
            const labelUList& depositingPatches
        );


    // The scheduler's wall source

        virtual const labelUList& wallFaces(const label i) const
        {
            return cellWallsOf(i);
        }

        virtual const UList<stepCollisions::wallPlane>& wallPlanes
        (
            const label i
        ) const
        {
            return cellPlanes_[spheres_.procOf[i]][spheres_.cellOf[i]];
        }

        virtual const labelUList& nearWalls(const label n) const;

        virtual const List<stepCollisions::wallFace>& walls() const
        {
            return walls_;
        }

        virtual vector wallVelocity(const label w, const point& x) const
        {
            const stepCollisions::wallFace& f = walls_[w];
            return motion_.velocity(f.patch, x, f.normal);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "WallFaces.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
