/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

template<class BinOp>
void Foam::sweptBoxGrid::forAllBins(const boundBox& box, const BinOp& op) const
{
    labelVector lo, hi;
    binRange(box, lo, hi);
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

template<class PairOp>
void Foam::sweptBoxGrid::forAllOverlapping(const PairOp& pair) const
{
    const label nBins = binStart_.size() - 1;

    for (label b = 0; b < nBins; ++b)
    {
        const label end = binStart_[b + 1];

        for (label u = binStart_[b]; u < end; ++u)
        {
            const boundBox& bp = binBoxes_[u];

            for (label v = u + 1; v < end; ++v)
            {
                const boundBox& bq = binBoxes_[v];

                if (!bp.overlaps(bq))
                {
                    continue;
                }

                const label p = binItems_[u];
                const label q = binItems_[v];

                // A pair sharing several bins is reported from one: the bin
                // of the lower corner of the boxes' intersection
                if (binOf(max(bp.min(), bq.min())) != b)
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
