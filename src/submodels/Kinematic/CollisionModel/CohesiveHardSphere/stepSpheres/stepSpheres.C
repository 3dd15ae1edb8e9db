/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "stepSpheres.H"
#include "HashTable.H"
#include "Map.H"
#include "ListOps.H"
#include "clearWithRoom.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::stepSpheres::clear(const label nSpheres)
{
    clearWithRoom(spheres, nSpheres);
    clearWithRoom(keys, nSpheres);
    clearWithRoom(xEnd, nSpheres);
    clearWithRoom(procOf, nSpheres);
    clearWithRoom(cellOf, nSpheres);
    clearWithRoom(appeared, nSpheres);
    images.clear();
    mass = 0;
    rMax = 0;
    UMax = 0;
}


void Foam::stepSpheres::resetPathChanged()
{
    pathChanged = boolList(spheres.size(), false);
}


void Foam::stepSpheres::unMirror
(
    const UList<labelPair>& hitKeys,
    const UList<scalar>& fractions,
    const UList<point>& points,
    const UList<vector>& normals,
    const scalar dt
)
{
    resetPathChanged();
    if (hitKeys.empty())
    {
        return;
    }

    typedef HashTable<label, labelPair, labelPair::Hash<>> keyTable;
    keyTable indexOf;
    forAll(keys, i)
    {
        indexOf.set(keys[i], i);
    }

    // The unobstructed end of each path, the latest reflection undone
    // first
    Map<point> endOf;
    labelList order;
    sortedOrder(fractions, order);
    forAllReverse(order, k)
    {
        const label hit = order[k];
        const label i = indexOf.lookup(hitKeys[hit], -1);
        if (i < 0)
        {
            FatalErrorInFunction
                << "Particle " << hitKeys[hit] << " hit a wall in the tracking"
                << " but is not in the cloud" << exit(FatalError);
        }
        if (!endOf.found(i))
        {
            endOf.set(i, xEnd[i]);
        }
        const vector& n = normals[hit];
        point& x = endOf[i];
        x -= 2*((x - points[hit]) & n)*n;
        vector& U = spheres[i].U;
        U -= 2*(U & n)*n;
    }

    forAllConstIters(endOf, iter)
    {
        stepCollisions::sphere& s = spheres[iter.key()];
        s.x = iter.val() - s.U*dt;
        pathChanged[iter.key()] = true;
    }
}


// ************************************************************************* //
