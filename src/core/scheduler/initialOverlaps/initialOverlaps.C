/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "initialOverlaps.H"
#include "sweptBoxGrid.H"
#include "ListOps.H"
#include "labelPair.H"

// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::List<Foam::initialOverlaps::overlap> Foam::initialOverlaps::find
(
    const UList<stepCollisions::sphere>& spheres,
    const UList<stepCollisions::image>& images,
    const UList<scalar>& appeared,
    const scalar deltaT
)
{
    // No new sphere (most steps): nothing to look for
    bool any = false;
    for (const scalar t : appeared)
    {
        any = any || t >= 0;
    }
    if (!any)
    {
        return List<overlap>();
    }

    // The spheres, then their images, each as the box of its path from its
    // appearance (new) or the step's start to the step's end
    const label nSpheres = spheres.size();
    auto itemOf = [&](const label p)
    {
        return p < nSpheres
            ? stepCollisions::image{p, Zero}
            : images[p - nSpheres];
    };
    sweptBoxGrid grid;
    grid.reset
    (
        nSpheres + images.size(),
        [&](const label p)
        {
            const stepCollisions::image it(itemOf(p));
            const stepCollisions::sphere& s = spheres[it.index];
            const vector r(s.r, s.r, s.r);
            const point x0
            (
                centre(s, max(appeared[it.index], scalar(0))) + it.shift
            );
            const point x1(centre(s, deltaT) + it.shift);
            return boundBox(min(x0, x1) - r, max(x0, x1) + r);
        }
    );

    DynamicList<overlap> found;
    grid.forAllOverlapping
    (
        [&](const label p, const label q)
        {
            const stepCollisions::image ip(itemOf(p));
            const stepCollisions::image iq(itemOf(q));
            label a = ip.index;
            label b = iq.index;
            // Two images, or a sphere with its own image: the pair is met
            // between a sphere and an image of the other, or not at all
            if (a == b || (p >= nSpheres && q >= nSpheres))
            {
                return;
            }
            if (appeared[a] < 0 && appeared[b] < 0)
            {
                return;
            }
            vector shift(iq.shift - ip.shift);
            if (b < a)
            {
                std::swap(a, b);
                shift = -shift;
            }
            // When both exist
            const scalar t = max(appeared[a], appeared[b]);
            const stepCollisions::sphere& sa = spheres[a];
            const stepCollisions::sphere& sb = spheres[b];
            const scalar sigma = sa.r + sb.r;
            const scalar distance =
                mag(centre(sb, t) + shift - centre(sa, t));
            if (distance < sigma*(1 - tolerance))
            {
                found.append(overlap{a, b, shift, t, sigma - distance});
            }
        }
    );

    // In order of a, then b, whatever the grid's order; a pair met both as
    // sphere-image and image-sphere (the same shift) once
    List<labelPair> key(found.size());
    forAll(found, k)
    {
        key[k] = labelPair(found[k].a, found[k].b);
    }
    labelList order;
    sortedOrder(key, order);
    DynamicList<overlap> sorted(found.size());
    for (const label k : order)
    {
        const overlap& o = found[k];
        if
        (
            sorted.size()
         && sorted.last().a == o.a
         && sorted.last().b == o.b
         && mag(sorted.last().shift - o.shift) <= tolerance*(mag(o.shift) + 1)
        )
        {
            continue;
        }
        sorted.append(o);
    }
    return List<overlap>(std::move(sorted));
}


bool Foam::initialOverlaps::coincident
(
    const UList<stepCollisions::sphere>& spheres,
    const overlap& o
)
{
    const stepCollisions::sphere& sa = spheres[o.a];
    const stepCollisions::sphere& sb = spheres[o.b];
    return
        mag(centre(sb, o.t) + o.shift - centre(sa, o.t))
     <= tolerance*(sa.r + sb.r);
}


Foam::label Foam::initialOverlaps::separate
(
    UList<stepCollisions::sphere>& spheres,
    const UList<stepCollisions::image>& images,
    const UList<scalar>& appeared,
    const scalar deltaT,
    UList<vector>& moved
)
{
    for (label pass = 0; pass < maxPasses; ++pass)
    {
        // Images follow their spheres: they are found again each pass
        const List<overlap> pairs(find(spheres, images, appeared, deltaT));
        if (pairs.empty())
        {
            return pass;
        }
        for (const overlap& o : pairs)
        {
            stepCollisions::sphere& sa = spheres[o.a];
            stepCollisions::sphere& sb = spheres[o.b];
            const vector d(centre(sb, o.t) + o.shift - centre(sa, o.t));
            const scalar distance = mag(d);
            const scalar depth = sa.r + sb.r - distance;
            if (depth <= 0 || distance <= tolerance*(sa.r + sb.r))
            {
                continue;
            }
            // To contact and a round-off beyond, the pair's centre of mass
            // where it was; each whole path shifted
            const vector n(d/distance);
            const scalar gap = depth + tolerance*(sa.r + sb.r);
            const scalar m = sa.m + sb.m;
            const vector da(-gap*(sb.m/m)*n);
            const vector db(gap*(sa.m/m)*n);
            sa.x += da;
            sb.x += db;
            moved[o.a] += da;
            moved[o.b] += db;
        }
    }
    return find(spheres, images, appeared, deltaT).empty() ? maxPasses : -1;
}


// ************************************************************************* //
