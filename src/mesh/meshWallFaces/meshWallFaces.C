/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "meshWallFaces.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * * * * Functions  * * * * * * * * * * * * * * * //

Foam::labelList Foam::meshWallFaces(const polyMesh& mesh)
{
    DynamicList<label> faces;
    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        if (isA<wallPolyPatch>(patch))
        {
            faces.append(identity(patch.size(), patch.start()));
        }
    }
    return labelList(std::move(faces));
}


// ************************************************************************* //
