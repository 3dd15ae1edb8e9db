/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "periodicLocator.H"
#include "globalMeshData.H"
#include "globalIndexAndTransform.H"
#include "indexedOctree.H"
#include "treeDataCell.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::periodicLocator::periodicLocator(const polyMesh& mesh)
:
    mesh_(mesh),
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


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::periodicLocator::locate(point& x) const
{
    const label celli = mesh_.cellTree().findInside(x);

    if (celli >= 0)
    {
        return celli;
    }

    for (const vector& t : translations_)
    {
        const point image(x + t);
        const label imagei = mesh_.cellTree().findInside(image);

        if (imagei >= 0)
        {
            x = image;
            return imagei;
        }
    }

    return -1;
}


// ************************************************************************* //
