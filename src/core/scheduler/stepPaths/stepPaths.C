/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "stepPaths.H"
#include "clearWithRoom.H"

#include <cstdint>
#include <cstring>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A key of a point's bits (splitmix64's mixing), which the numbering of
//  faces and deposits (that a split changes) does not change
Foam::labelPair pointKey(const Foam::point& p)
{
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (Foam::direction k = 0; k < 3; ++k)
    {
        // -0 and +0 alike
        const double c = p[k] + 0.0;
        std::uint64_t bits;
        std::memcpy(&bits, &c, sizeof bits);
        h = (h ^ bits)*0xBF58476D1CE4E5B9ull;
        h ^= h >> 31;
    }
    return Foam::labelPair(Foam::label(h >> 33), Foam::label(h & 0x7fffffffull));
}

} // End anonymous namespace

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::stepPaths::stepPaths(const wallSource& source)
:
    source_(source),
    deltaT_(0),
    nStart_(0),
    gridU_(Zero),
    lastMeanU_(Zero),
    stepped_(false),
    nFixedStart_(0)
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::stepPaths::resolve(label& i, vector& shift) const
{
    while (successor_[i] >= 0)
    {
        // An agglomerate is in its first parent's frame
        const label k = successor_[i] - nStart_;
        if (parents_[k].second() == i)
        {
            shift -= parentShift_[k];
        }
        i = successor_[i];
    }
}


Foam::boundBox Foam::stepPaths::fixedBox
(
    const label d,
    const scalar t
) const
{
    // At rest, it moves at -gridU_ in the grid's frame
    const sphere& s = fixed_[d];
    return sweptBox(s.x - gridU_*t, s.x - gridU_*deltaT_, s.r);
}


void Foam::stepPaths::neighboursOf
(
    const label i,
    const scalar t,
    DynamicList<image>& nbrs
) const
{
    nbrs.clear();

    // Where sphere i is seen: itself, the frames of the spheres behind it
    // (an agglomerate's parents, which may have met across a periodic
    // boundary) and the images of the given ones, each by its shift in i's
    // frame
    DynamicList<vector> shifts(1, Zero);
    DynamicList<image> pending(1, image{i, Zero});
    auto addShift = [&shifts](const vector& s)
    {
        if (!shifts.found(s))
        {
            shifts.append(s);
        }
    };
    while (pending.size())
    {
        const image j(pending.remove());
        addShift(j.shift);
        if (j.index < nStart_)
        {
            for
            (
                label k = firstImage_[j.index];
                k >= 0;
                k = nextImage_[k]
            )
            {
                addShift(j.shift + items_[k].shift);
            }
        }
        else
        {
            const label k = j.index - nStart_;
            const labelPair& parents = parents_[k];
            pending.append(image{parents.first(), j.shift});
            pending.append
            (
                image{parents.second(), j.shift - parentShift_[k]}
            );
        }
    }

    const boundBox box(pathBox(i, t));
    DynamicList<label> found;
    for (const vector& s : shifts)
    {
        grid_.overlapping(boundBox(box.min() + s, box.max() + s), found);

        for (const label p : found)
        {
            const image it(item(p));
            image nbr{it.index, it.shift - s};
            if (nbr.index < 0)
            {
                // A deposit (index -1 - d)
                nbrs.append(nbr);
                continue;
            }
            resolve(nbr.index, nbr.shift);
            if (nbr.index != i)
            {
                nbrs.append(nbr);
            }
        }
    }
}


void Foam::stepPaths::queuePair
(
    const label i,
    const label b,
    const vector& shift,
    const scalar t
)
{
    // From the smaller key's side: the same arithmetic whichever of the
    // two looks (-shift is exact)
    if (key_[b] < key_[i])
    {
        queuePair(b, i, -shift, t);
        return;
    }

    const sphere& si = spheres_[i];
    const sphere& sb = spheres_[b];

    const vector d(positionAt(b, t) + shift - positionAt(i, t));
    const scalar sigma = si.r + sb.r;
    const scalar tau = contactTime(d, sb.U - si.U, sigma);

    if (tau < 0 || t + tau > deltaT_)
    {
        return;
    }

    // A pair just collided and left approaching by the law collides once:
    // its next contact is the same one, at the contact distance to within
    // the round-off of the positions (which may make it a time of 1e-19 s
    // rather than 0)
    if
    (
        lastTime_[i] == t
     && lastPartner_[i] == b
     && magSqr(d) <= sqr(sigma*(1 + 1e-9))
    )
    {
        return;
    }

    queue_.push
    (
        event
        {
            t + tau, i, b, -1, -1, shift, version_[i], version_[b],
            key_[i], key_[b]
        }
    );
}


void Foam::stepPaths::queueWall
(
    const label i,
    const label w,
    const scalar t
)
{
    const sphere& s = spheres_[i];
    const wallFace& wf = source_.walls()[w];

    const point x(positionAt(i, t));
    const scalar un = s.U & wf.normal;

    // A wall law leaves a captured sphere moving along the wall: its
    // round-off approach is none
    if (wf.law >= 0 && !(un > 1e-12*mag(s.U)))
    {
        return;
    }

    const scalar tau = stepWalls::wallContactTime
    (
        (x - wf.centre) & wf.normal,
        un,
        s.r
    );

    if (tau < 0 || t + tau > deltaT_)
    {
        return;
    }

    // The law left the sphere at most moving along the plane it just hit
    // (of this face or a neighbour within it): no round-off re-collision
    if
    (
        lastWallTime_[i] == t
     && (wf.normal & source_.walls()[lastWall_[i]].normal) > 1 - 1e-9
     && ((x - wf.centre) & wf.normal) > -s.r*(1 + 1e-9)
    )
    {
        return;
    }

    // Where the sphere then touches the plane must be on the face
    const point xc(x + s.U*tau);
    const point onPlane(xc - (((xc - wf.centre) & wf.normal))*wf.normal);

    if (!stepWalls::withinFace(onPlane, wf, s.r))
    {
        return;
    }

    queue_.push
    (
        event
        {
            t + tau, i, -1, w, -1, Zero, version_[i], -1, key_[i],
            pointKey(wf.centre)
        }
    );
}


void Foam::stepPaths::queueFixed
(
    const label i,
    const label d,
    const vector& shift,
    const scalar t
)
{
    const sphere& si = spheres_[i];
    const sphere& sd = fixed_[d];

    const scalar tau =
        contactTime(sd.x + shift - positionAt(i, t), -si.U, si.r + sd.r);

    if (tau < 0 || t + tau > deltaT_)
    {
        return;
    }

    queue_.push
    (
        event
        {
            t + tau, i, -1, -1, d, shift, version_[i], -1, key_[i],
            pointKey(sd.x)
        }
    );
}


void Foam::stepPaths::queueAll(const label i, const scalar t)
{
    // The new path joins the grid, for the spheres that look later
    items_.append(image{i, Zero});
    pathItem_[i] = grid_.add(pathBox(i, t), pathItem_[i]);

    DynamicList<image> nbrs;
    neighboursOf(i, t, nbrs);

    for (const image& nbr : nbrs)
    {
        if (nbr.index < 0)
        {
            queueFixed(i, -1 - nbr.index, nbr.shift, t);
        }
        else
        {
            queuePair(i, nbr.index, nbr.shift, t);
        }
    }

    queueWalls(i, t);
}


void Foam::stepPaths::queueWalls(const label i, const scalar t)
{
    const label host = host_[i];
    const labelUList& faces = source_.wallFaces(host);
    if (faces.empty())
    {
        return;
    }

    const sphere& s = spheres_[i];
    const point x(positionAt(i, t));

    // The time left, beyond round-off in queueWall's t + tau
    const scalar T = (deltaT_ - t) + 1e-9*deltaT_;

    for (const wallPlane& g : source_.wallPlanes(host))
    {
        if (stepWalls::mayReach(g, x, s.U, s.r, T))
        {
            for (label k = g.start; k < g.end; ++k)
            {
                queueWall(i, faces[k], t);
            }
        }
    }
}


void Foam::stepPaths::setOff(const label a, const scalar t)
{
    tLast_[a] = t;
    ++version_[a];
    ++nCollided_[a];

    queueAll(a, t);
}


void Foam::stepPaths::fix
(
    const label a,
    const scalar t,
    const label patch
)
{
    sphere s(spheres_[a]);
    s.x = positionAt(a, t);
    s.U = Zero;
    s.omega = Zero;

    const label d = fixed_.size();
    fixed_.append(s);
    fixedPatch_.append(patch);
    fixedTime_.append(t);
    deposited_[a] = true;
    ++version_[a];

    const boundBox box(fixedBox(d, t));
    items_.append(image{-1 - d, Zero});
    grid_.add(box);

    // The spheres whose paths may meet it from now on (each later path
    // finds it by itself)
    DynamicList<label> found;
    grid_.overlapping(box, found);
    for (const label p : found)
    {
        image nbr(item(p));
        if (nbr.index < 0)
        {
            continue;
        }
        resolve(nbr.index, nbr.shift);
        if (nbr.index != a && !deposited_[nbr.index])
        {
            queueFixed(nbr.index, d, -nbr.shift, t);
        }
    }
}


void Foam::stepPaths::agglomerate
(
    const label a,
    const label b,
    const vector& shift,
    const scalar t,
    const sphere& merged
)
{
    // Copies first: append may move the lists' storage
    const label k = spheres_.size();
    const label host = host_[a];
    const label nCollided = max(nCollided_[a], nCollided_[b]) + 1;
    // An agglomerate takes the smaller key of its parents
    const labelPair key(key_[a] < key_[b] ? key_[a] : key_[b]);

    spheres_.append(merged);
    tLast_.append(t);
    version_.append(1);
    nCollided_.append(nCollided);
    successor_.append(-1);
    parents_.append(labelPair(a, b));
    parentShift_.append(shift);
    host_.append(host);
    key_.append(key);
    lastPartner_.append(-1);
    lastTime_.append(-1);
    lastWall_.append(-1);
    lastWallTime_.append(-1);
    deposited_.append(false);
    pathItem_.append(-1);

    successor_[a] = k;
    successor_[b] = k;
    ++version_[a];
    ++version_[b];

    queueAll(k, t);
}


void Foam::stepPaths::start
(
    const scalar deltaT,
    DynamicList<sphere>& spheres,
    DynamicList<labelPair>& keys,
    const UList<image>& images,
    const UList<sphere>& deposits,
    const labelUList& depositPatches,
    DynamicList<candidate>* candidates
)
{
    const label n = spheres.size();
    deltaT_ = deltaT;
    nStart_ = n;

    spheres_.swap(spheres);
    key_.swap(keys);
    clearWithRoom(host_, n);
    host_.setSize(n);
    forAll(host_, i)
    {
        host_[i] = i;
    }
    for (DynamicList<scalar>* l : {&tLast_, &lastTime_, &lastWallTime_})
    {
        clearWithRoom(*l, n);
    }
    tLast_.setSize(n, scalar(0));
    lastTime_.setSize(n, scalar(-1));
    lastWallTime_.setSize(n, scalar(-1));
    for (DynamicList<label>* l : {&version_, &nCollided_})
    {
        clearWithRoom(*l, n);
        l->setSize(n, label(0));
    }
    for
    (
        DynamicList<label>* l
      : {&successor_, &lastPartner_, &lastWall_, &pathItem_}
    )
    {
        clearWithRoom(*l, n);
        l->setSize(n, label(-1));
    }
    parents_.clear();
    parentShift_.clear();
    clearWithRoom(deposited_, n);
    deposited_.setSize(n, false);
    fixed_ = deposits;
    fixedPatch_ = depositPatches;
    fixedTime_.clear();
    nFixedStart_ = deposits.size();

    // The grid's frame: the mean velocity of the last step's spheres,
    // summed as their boxes were made (these spheres' at the first step).
    // Any frame finds every contact; a mean of a flow that changes little
    // from step to step keeps the boxes short without a pass of its own
    if (!stepped_)
    {
        lastMeanU_ = Zero;
        for (const sphere& s : spheres_)
        {
            lastMeanU_ += s.U;
        }
        lastMeanU_ /= max(n, label(1));
        stepped_ = true;
    }
    gridU_ = lastMeanU_;

    // The grid's items: the given spheres, their images, the deposits
    clearWithRoom(items_, images.size() + fixed_.size());
    clearWithRoom(firstImage_, n);
    firstImage_.setSize(n, label(-1));
    clearWithRoom(nextImage_, images.size());
    nextImage_.setSize(images.size());
    items_.append(images);
    forAllReverse(images, k)
    {
        nextImage_[k] = firstImage_[images[k].index];
        firstImage_[images[k].index] = k;
    }
    forAll(fixed_, d)
    {
        items_.append(image{-1 - d, Zero});
    }
    vector sumU(Zero);
    grid_.reset
    (
        n + items_.size(),
        [this, &sumU](const label p)
        {
            if (p < nStart_)
            {
                // pathBox(p, 0), without positionAt's start times (all 0)
                const sphere& s = spheres_[p];
                sumU += s.U;
                return sweptBox
                (
                    s.x,
                    (s.x + s.U*deltaT_) - gridU_*deltaT_,
                    s.r
                );
            }
            const image im(items_[p - nStart_]);
            if (im.index < 0)
            {
                return fixedBox(-1 - im.index, 0);
            }
            const boundBox bb(pathBox(im.index, 0));
            return boundBox(bb.min() + im.shift, bb.max() + im.shift);
        }
    );
    lastMeanU_ = sumU/max(n, label(1));

    // Pairs of a sphere with a sphere or an image (items after the given
    // spheres); a pair of two images repeats a pair with one of them
    grid_.forAllOverlapping
    (
        [this, candidates](const label p, const label q)
        {
            const image a(item(p));
            const image b(item(q));
            if (b.index < 0)
            {
                // A deposit (the last items), met by a sphere or an image
                if (a.index >= 0)
                {
                    queueFixed(a.index, -1 - b.index, b.shift - a.shift, 0);
                }
            }
            else if (p < nStart_ && b.index != p)
            {
                if (candidates)
                {
                    candidates->append(candidate{p, b.index, b.shift});
                }
                queuePair(p, b.index, b.shift, 0);
            }
        }
    );

    for (const label i : source_.nearWalls(nStart_))
    {
        queueWalls(i, 0);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::stepPaths::recycle
(
    DynamicList<sphere>& spheres,
    DynamicList<labelPair>& keys
)
{
    spheres.clearStorage();
    spheres.swap(spheres_);
    spheres.clear();
    keys.clearStorage();
    keys.swap(key_);
    keys.clear();
}


Foam::stepPaths::image Foam::stepPaths::origin(const label i) const
{
    image best{i, Zero};
    DynamicList<image> pending(1, best);

    while (pending.size())
    {
        const image s(pending.remove());
        if (s.index < nStart_)
        {
            if (best.index >= nStart_ || key_[s.index] < key_[best.index])
            {
                best = s;
            }
        }
        else
        {
            const label k = s.index - nStart_;
            const labelPair& parents = parents_[k];
            pending.append(image{parents.first(), s.shift});
            pending.append
            (
                image{parents.second(), s.shift + parentShift_[k]}
            );
        }
    }

    return best;
}


Foam::stepPaths::sphere Foam::stepPaths::final(const label i) const
{
    sphere s(spheres_[i]);
    s.x = positionAt(i, deltaT_);
    return s;
}


void Foam::stepPaths::clearStorage()
{
    for (DynamicList<scalar>* l : {&tLast_, &lastTime_, &lastWallTime_, &fixedTime_})
    {
        l->clearStorage();
    }
    for
    (
        DynamicList<label>* l
      : {
            &version_, &nCollided_, &successor_, &host_, &lastPartner_,
            &lastWall_, &fixedPatch_, &pathItem_, &firstImage_, &nextImage_
        }
    )
    {
        l->clearStorage();
    }
    spheres_.clearStorage();
    key_.clearStorage();
    parents_.clearStorage();
    parentShift_.clearStorage();
    fixed_.clearStorage();
    deposited_.clearStorage();
    items_.clearStorage();
    grid_.clearStorage();
    decltype(queue_)().swap(queue_);
}


// ************************************************************************* //
