/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sweptBoxGrid.H"
#include "clearWithRoom.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sweptBoxGrid::sweptBoxGrid()
:
    boxes_(),
    origin_(Zero),
    invBinSize_(1),
    nBins_(1, 1, 1),
    binStart_(),
    binItems_(),
    binBoxes_(),
    added_(),
    stamp_(),
    query_(0)
{
    DynamicList<boundBox> none;
    reset(none);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::sweptBoxGrid::binRange
(
    const boundBox& box,
    labelVector& lo,
    labelVector& hi
) const
{
    // Clamped before truncation (the floor, once not negative)
    for (direction d = 0; d < 3; ++d)
    {
        const scalar n = nBins_[d] - 1;
        const scalar o = origin_[d];
        lo[d] = label(min(max((box.min()[d] - o)*invBinSize_, scalar(0)), n));
        hi[d] = label(min(max((box.max()[d] - o)*invBinSize_, scalar(0)), n));
    }
}


Foam::label Foam::sweptBoxGrid::binOf(const point& p) const
{
    labelVector lo, hi;
    binRange(boundBox(p, p), lo, hi);
    return index(lo.x(), lo.y(), lo.z());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sweptBoxGrid::reset(DynamicList<boundBox>& given)
{
    boxes_.swap(given);
    const UList<boundBox>& boxes = boxes_;
    clearWithRoom(stamp_, boxes.size());
    stamp_.setSize(boxes.size(), label(-1));
    added_.clear();
    origin_ = Zero;
    invBinSize_ = 1;
    nBins_ = labelVector(1, 1, 1);
    binItems_.clear();
    binBoxes_.clear();
    binStart_.clear();
    binStart_.setSize(2, label(0));

    const label nGiven = boxes.size();
    if (!nGiven)
    {
        return;
    }

    boundBox all(boxes[0]);
    scalar sumSide = 0;
    for (const boundBox& bb : boxes)
    {
        all.add(bb);
        sumSide += cmptMax(bb.span());
    }

    origin_ = all.min();
    scalar binSize = max(2*sumSide/nGiven, VSMALL);

    // Bins in each direction for a bin size, one in directions of no extent
    const scalar maxBins = scalar(nGiven) + 8;
    const vector span(all.span());
    auto binsFor = [&span, maxBins](const scalar h)
    {
        labelVector n;
        for (direction d = 0; d < 3; ++d)
        {
            n[d] = label(min(max(std::ceil(span[d]/h), scalar(1)), maxBins));
        }
        return n;
    };

    // Grow the bins until there are at most as many as boxes (more, in a
    // dilute scene, cost cache misses and find no more pairs), scaling by the
    // excess in the directions that have more than one bin
    for (nBins_ = binsFor(binSize); ; nBins_ = binsFor(binSize))
    {
        const scalar n =
            scalar(nBins_.x())*scalar(nBins_.y())*scalar(nBins_.z());
        if (n <= maxBins)
        {
            break;
        }
        label dims = 0;
        for (direction d = 0; d < 3; ++d)
        {
            dims += (nBins_[d] > 1);
        }
        binSize *= 1.01*std::pow(n/maxBins, 1.0/max(dims, label(1)));
    }

    invBinSize_ = 1/binSize;
    const label nBins = nBins_.x()*nBins_.y()*nBins_.z();

    // Counting sort of the items into the bins they cover: counts, their
    // running sums (where each bin ends), then each item in front of its
    // bins' ends, which leaves them at their starts
    binStart_.clear();
    binStart_.setSize(nBins + 1, label(0));
    for (const boundBox& bb : boxes)
    {
        forAllBins(bb, [this](const label b) { ++binStart_[b]; });
    }
    for (label b = 1; b <= nBins; ++b)
    {
        binStart_[b] += binStart_[b - 1];
    }

    clearWithRoom(binItems_, binStart_[nBins]);
    clearWithRoom(binBoxes_, binStart_[nBins]);
    binItems_.setSize(binStart_[nBins]);
    binBoxes_.setSize(binStart_[nBins]);
    forAll(boxes, p)
    {
        forAllBins
        (
            boxes[p],
            [&](const label b)
            {
                const label u = --binStart_[b];
                binItems_[u] = p;
                binBoxes_[u] = boxes[p];
            }
        );
    }
}


void Foam::sweptBoxGrid::release(DynamicList<boundBox>& storage)
{
    storage.clearStorage();
    storage.swap(boxes_);
    storage.clear();
}


Foam::label Foam::sweptBoxGrid::add
(
    const boundBox& box,
    const label replaced
)
{
    // An added item that the new one replaces leaves its bins, so that
    // bins hold one path per sphere however often it collides
    if (replaced >= 0)
    {
        forAllBins
        (
            boxes_[replaced],
            [&](const label b)
            {
                DynamicList<label>& items = added_[b];
                const label k = items.find(replaced);
                items[k] = items.last();
                items.remove();
            }
        );
    }

    const label p = boxes_.size();
    boxes_.append(box);
    stamp_.append(-1);

    forAllBins(box, [&](const label b) { added_(b).append(p); });

    return p;
}


void Foam::sweptBoxGrid::overlapping
(
    const boundBox& box,
    DynamicList<label>& items
) const
{
    items.clear();
    ++query_;

    auto meet = [&](const label p)
    {
        if (stamp_[p] != query_ && boxes_[p].overlaps(box))
        {
            stamp_[p] = query_;
            items.append(p);
        }
    };

    forAllBins
    (
        box,
        [&](const label b)
        {
            for (label u = binStart_[b]; u < binStart_[b + 1]; ++u)
            {
                meet(binItems_[u]);
            }
            const auto iter = added_.cfind(b);
            if (iter.found())
            {
                for (const label p : *iter)
                {
                    meet(p);
                }
            }
        }
    );
}


// ************************************************************************* //
