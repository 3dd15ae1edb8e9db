/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "stepWalls.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

bool Foam::stepWalls::withinFace
(
    const point& p,
    const wallFace& w,
    const scalar tol
)
{
    const label n = w.points.size();

    for (label i = 0; i < n; ++i)
    {
        const point& a = w.points[i];
        const vector e(w.points[(i + 1) % n] - a);

        // Boundary faces turn anticlockwise about their outward normal
        if ((((e ^ (p - a)) & w.normal)) < -tol*mag(e))
        {
            return false;
        }
    }
    return true;
}


Foam::List<Foam::stepWalls::wallPlane> Foam::stepWalls::groupWalls
(
    const UList<wallFace>& walls,
    labelList& faces
)
{
    // Each face joins one of the last few runs whose normal it shares, or
    // starts one: faces of a patch come in order along it, and a long
    // search would cost a mesh of curved walls its square
    const label searched = 8;
    DynamicList<wallPlane> runs;
    labelList runOf(faces.size());
    forAll(faces, k)
    {
        const wallFace& w = walls[faces[k]];
        const label oldest = max(runs.size() - searched, label(0));
        label g = runs.size() - 1;
        while (g >= oldest && mag(w.normal - runs[g].normal) > 1e-3)
        {
            --g;
        }
        if (g < oldest)
        {
            g = runs.size();
            runs.append(wallPlane{w.centre, w.normal, 0, 0, 0, 0});
        }
        runOf[k] = g;
        ++runs[g].end;
    }

    // The runs' faces in order, with their bounds
    label start = 0;
    for (wallPlane& g : runs)
    {
        g.start = start;
        start += g.end;
        g.end = g.start;
    }
    labelList ordered(faces.size());
    forAll(faces, k)
    {
        wallPlane& g = runs[runOf[k]];
        const wallFace& w = walls[faces[k]];
        g.tilt = max(g.tilt, mag(w.normal - g.normal));
        g.lowest = min(g.lowest, (w.centre - g.origin) & w.normal);
        ordered[g.end++] = faces[k];
    }
    faces.transfer(ordered);

    return List<wallPlane>(std::move(runs));
}



// ************************************************************************* //
