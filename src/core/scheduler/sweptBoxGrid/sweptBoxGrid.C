/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sweptBoxGrid.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sweptBoxGrid::sweptBoxGrid()
:
    boxes_(),
    origin_(Zero),
    binLow_(Zero),
    invBinSize_(vector::one),
    nBins_(1, 1, 1),
    binStart_(),
    binItems_(),
    oneBin_(),
    added_(),
    stamp_(),
    query_(0)
{
    clear(0);
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

void Foam::sweptBoxGrid::clear(const label nItems)
{
    clearWithRoom(boxes_, nItems);
    clearWithRoom(stamp_, nItems);
    stamp_.setSize(nItems, label(-1));
    added_.clear();
    origin_ = Zero;
    binLow_ = Zero;
    invBinSize_ = vector::one;
    nBins_ = labelVector(1, 1, 1);
    binItems_.clear();
    binStart_.clear();
    binStart_.setSize(2, label(0));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sweptBoxGrid::clearStorage()
{
    boxes_.clearStorage();
    stamp_.clearStorage();
    binItems_.clearStorage();
    oneBin_.clearStorage();
    binStart_.clearStorage();
    clear(0);
}


Foam::label Foam::sweptBoxGrid::add
(
    const boundBox& box,
    const label replaced
)
{
    // An added item that the new one replaces leaves its bins, so that
    // bins hold one path per sphere however often it collides
    const floatBox f(toFloat(box));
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
    boxes_.append(f);
    stamp_.append(-1);

    forAllBins(f, [&](const label b) { added_(b).append(p); });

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
    const floatBox f(toFloat(box));

    auto meet = [&](const label p)
    {
        if (stamp_[p] != query_ && boxes_[p].overlaps(f))
        {
            stamp_[p] = query_;
            items.append(p);
        }
    };

    forAllBins
    (
        f,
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
