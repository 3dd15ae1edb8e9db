/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "periodicTranslations.H"
#include "globalMeshData.H"
#include "globalIndexAndTransform.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::periodicTranslations::periodicTranslations(const polyMesh& mesh)
:
    translations_()
{
    const globalIndexAndTransform& transforms =
        mesh.globalData().globalTransforms();

    for (const vectorTensorTransform& T : transforms.transformPermutations())
    {
        if (T.hasR())
        {
            FatalErrorInFunction
                << "The mesh has a rotational cyclic patch: the cohesive"
                << " hard-sphere model supports translational cyclic"
                << " patches only" << nl
                << exit(FatalError);
        }
        if (mag(T.t()) > 0)
        {
            translations_.append(T.t());
            translations_.append(-T.t());
        }
    }
}


// ************************************************************************* //
