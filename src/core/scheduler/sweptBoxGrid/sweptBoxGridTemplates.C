/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class BinOp>
void Foam::sweptBoxGrid::forAllBins(const floatBox& box, const BinOp& op) const
{
    labelVector lo, hi;
    for (direction d = 0; d < 3; ++d)
    {
        lo[d] = binIndex(d, box.lo[d]);
        hi[d] = binIndex(d, box.hi[d]);
    }
    for (label k = lo.z(); k <= hi.z(); ++k)
    {
        for (label j = lo.y(); j <= hi.y(); ++j)
        {
            for (label i = lo.x(); i <= hi.x(); ++i)
            {
                op(index(i, j, k));
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class BoxOf>
void Foam::sweptBoxGrid::reset(const label nGiven, const BoxOf& boxOf)
{
    clear(nGiven);
    if (!nGiven)
    {
        return;
    }

    // One pass: each box kept, relative to the first's corner
    const boundBox first(boxOf(0));
    origin_ = first.min();
    boundBox all(first);
    vector sumSpan(Zero);
    for (label p = 0; p < nGiven; ++p)
    {
        const boundBox bb(p ? boxOf(p) : first);
        all.add(bb);
        sumSpan += bb.span();
        boxes_.append(toFloat(bb));
    }
    binLow_ = all.min() - origin_;

    // Each direction's side from the boxes' sides in it, twice their mean
    // side: paths along a shear flow are long and thin, and square bins of
    // their length would hold many that pass side by side (long bins for
    // the long, thin paths)
    vector binSize(max(2*sumSpan/nGiven, vector::uniform(VSMALL)));

    // Bins in each direction for the bins' sides, one in directions of no
    // extent (the normal of a 2-D case)
    const scalar maxBins = scalar(nGiven) + 8;
    const vector span(all.span());
    auto binsFor = [&span, maxBins](const vector& h)
    {
        labelVector n;
        for (direction d = 0; d < 3; ++d)
        {
            n[d] = label(min(max(std::ceil(span[d]/h[d]), scalar(1)), maxBins));
        }
        return n;
    };

    // Grow the bins until there are at most as many as boxes (more, in a
    // dilute scene, cost cache misses and find no more pairs), scaling by the
    // excess in the directions that have more than one bin, so that memory
    // and time stay linear in the number of spheres for any spread of the
    // particles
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

    invBinSize_ = cmptDivide(vector::one, binSize);
    const label nBins = nBins_.x()*nBins_.y()*nBins_.z();

    // Counting sort of the items into the bins they cover, linear in their
    // number: counts, their running sums (where each bin ends), then each
    // item in front of its bins' ends, which leaves them at their starts
    binStart_.clear();
    binStart_.setSize(nBins + 1, label(0));
    clearWithRoom(oneBin_, nGiven);
    for (const floatBox& f : boxes_)
    {
        label last = -1;
        label nCovered = 0;
        forAllBins
        (
            f,
            [&](const label b)
            {
                ++binStart_[b];
                last = b;
                ++nCovered;
            }
        );
        oneBin_.append(nCovered == 1 ? last : -1);
    }
    for (label b = 1; b <= nBins; ++b)
    {
        binStart_[b] += binStart_[b - 1];
    }

    clearWithRoom(binItems_, binStart_[nBins]);
    binItems_.setSize(binStart_[nBins]);
    forAll(boxes_, p)
    {
        if (oneBin_[p] >= 0)
        {
            binItems_[--binStart_[oneBin_[p]]] = p;
            continue;
        }
        forAllBins
        (
            boxes_[p],
            [&](const label b)
            {
                binItems_[--binStart_[b]] = p;
            }
        );
    }
}


template<class PairOp>
void Foam::sweptBoxGrid::forAllOverlapping(const PairOp& pair) const
{
    const label nBins = binStart_.size() - 1;

    for (label b = 0; b < nBins; ++b)
    {
        const label end = binStart_[b + 1];

        for (label u = binStart_[b]; u < end - 1; ++u)
        {
            const label p = binItems_[u];
            const floatBox& bp = boxes_[p];

            for (label v = u + 1; v < end; ++v)
            {
                const label q = binItems_[v];
                const floatBox& bq = boxes_[q];

                if (!bp.overlaps(bq))
                {
                    continue;
                }

                // A pair sharing several bins is reported from one: the bin
                // of the lower corner of the boxes' intersection
                const label corner = index
                (
                    binIndex(0, max(bp.lo[0], bq.lo[0])),
                    binIndex(1, max(bp.lo[1], bq.lo[1])),
                    binIndex(2, max(bp.lo[2], bq.lo[2]))
                );
                if (corner != b)
                {
                    continue;
                }

                if (p < q)
                {
                    pair(p, q);
                }
                else
                {
                    pair(q, p);
                }
            }
        }
    }
}


// ************************************************************************* //
