/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "tetPositions.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::tetPositions::tetPositions(const polyMesh& mesh)
:
    mesh_(mesh),
    faceStart_(mesh.nFaces() + 1),
    facePoints_()
{
    const faceList& faces = mesh.faces();
    const labelList& basePoints = mesh.tetBasePtIs();

    faceStart_[0] = 0;
    forAll(faces, facei)
    {
        faceStart_[facei + 1] = faceStart_[facei] + faces[facei].size() + 1;
    }

    // tetIndices::faceTriIs: the tet of tetPt t of face f has the points
    // f[b], f[(b + t) % n] and the next, b the base point (0 if the face
    // has none), swapped when the cell is not the face's owner
    facePoints_.setSize(faceStart_.last());
    forAll(faces, facei)
    {
        const face& f = faces[facei];
        const label n = f.size();
        const label b = max(basePoints[facei], label(0));
        label* pts = &facePoints_[faceStart_[facei]];
        for (label k = 0; k <= n; ++k)
        {
            pts[k] = f[(b + k) % n];
        }
    }
}


// ************************************************************************* //
