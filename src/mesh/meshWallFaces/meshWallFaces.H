/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Function
    Foam::meshWallFaces

Description
    The faces of a mesh's wall patches (wallPolyPatch), patch by patch in
    the boundary's order: the walls the collision model collides with and
    the injection keeps its particles clear of.

Usage
    \verbatim
    const labelList faces(meshWallFaces(mesh));
    const indexedOctree<treeDataFace> walls
    (
        treeDataFace(false, mesh, faces), bb, 8, 10, 3.0    // bb: its box
    );
    \endverbatim

SourceFiles
    meshWallFaces.C

See also
    Foam::WallFaces
    Foam::RandomNonOverlappingInjection

\*---------------------------------------------------------------------------*/

#ifndef meshWallFaces_H
#define meshWallFaces_H

#include "polyMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The mesh's wall faces, patch by patch
labelList meshWallFaces(const polyMesh& mesh);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
