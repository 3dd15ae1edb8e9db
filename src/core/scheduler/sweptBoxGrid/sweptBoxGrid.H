/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::sweptBoxGrid

Description
    Broad phase of the step's contacts: a uniform grid of bins over the
    boxes that the spheres sweep in a step (path plus radius), so that only
    spheres whose boxes overlap are tested.

    Every pair of given boxes that overlap is reported once
    (forAllOverlapping), and every item, given or added, whose box overlaps
    a query box once (overlapping). The boxes kept contain the boxes given,
    so that no overlap is lost (a few more candidates, of no contact).
    Boxes of paths that change within the step are added later (an added
    box may replace one added before). Memory and time stay linear in the
    number of spheres for any spread of the particles; the storage is kept
    between resets, until clearStorage.

Usage
    \verbatim
    sweptBoxGrid grid;
    grid.reset(n, [&](const label p) { return sweptBox(p); });  // boundBox
    grid.forAllOverlapping([&](const label p, const label q) { test(p, q); });
    const label a = grid.add(newBox);       // a path changed in the step
    grid.overlapping(newBox, candidates);   // items given or added
    \endverbatim

SourceFiles
    sweptBoxGrid.C
    sweptBoxGridTemplates.C

See also
    Foam::stepCollisions
    Foam::clearWithRoom

\*---------------------------------------------------------------------------*/

#ifndef sweptBoxGrid_H
#define sweptBoxGrid_H

#include "boundBox.H"
#include "labelVector.H"
#include "DynamicList.H"
#include "Map.H"
#include "clearWithRoom.H"

#include <cfloat>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class sweptBoxGrid Declaration
\*---------------------------------------------------------------------------*/

class sweptBoxGrid
{
    // Private data types

        //- A box relative to the grid's origin, rounded outward to floats:
        //  it contains the box given, so that no overlap is lost, at half
        //  the memory (a few more candidates, of no contact, in a domain
        //  many orders of magnitude larger than the boxes)
        struct floatBox
        {
            float lo[3];
            float hi[3];

            bool overlaps(const floatBox& b) const
            {
                return
                    lo[0] <= b.hi[0] && b.lo[0] <= hi[0]
                 && lo[1] <= b.hi[1] && b.lo[1] <= hi[1]
                 && lo[2] <= b.hi[2] && b.lo[2] <= hi[2];
            }
        };


    // Private data

        //- Box of each item: those given, then those added
        DynamicList<floatBox> boxes_;

        //- Origin of the items' coordinates: the first given box's corner
        point origin_;

        //- Lowest corner of the bins, relative to the origin
        vector binLow_;

        //- Inverse of the bins' side in each direction
        vector invBinSize_;

        //- Bins in each direction
        labelVector nBins_;

        //- Items given, bin by bin: binItems_[binStart_[b] .. binStart_[b+1])
        //  (kept between resets, as every list here, for their storage).
        //  Items alone: in a dilute scene most bins hold one, whose box the
        //  pair search never reads, and the sort writes a fifth as much
        DynamicList<label> binStart_;
        DynamicList<label> binItems_;

        //- The bin of each given item whose box lies in one (-1 if in
        //  more), from the sort's count for its placing
        DynamicList<label> oneBin_;

        //- Items added, by bin: each added item in a list of each of its
        //  own bins (the given ones are sorted into binItems_ at once)
        Map<DynamicList<label>> added_;

        //- Last query that met each item (no item reported twice)
        mutable DynamicList<label> stamp_;
        mutable label query_;


    // Private Member Functions

        //- The box relative to the origin, containing it
        floatBox toFloat(const boundBox& box) const
        {
            // The subtraction is monotonic, so containment survives it; the
            // conversion is then rounded outward, by more than its rounding
            // error (half a float's epsilon relative (2^-24), or the least
            // float)
            const scalar pad = 1.0/4194304;     // 2^-22
            floatBox f;
            for (direction d = 0; d < 3; ++d)
            {
                const scalar lo = box.min()[d] - origin_[d];
                const scalar hi = box.max()[d] - origin_[d];
                f.lo[d] = float(lo - (mag(lo)*pad + FLT_MIN));
                f.hi[d] = float(hi + (mag(hi)*pad + FLT_MIN));
            }
            return f;
        }

        //- Bin index in direction d of a coordinate relative to the origin
        label binIndex(const direction d, const scalar x) const
        {
            // Clamped before truncation (the floor, once not negative):
            // boxes that reach outside the grid fall into its edge bins
            return label
            (
                min(max((x - binLow_[d])*invBinSize_[d], scalar(0)), nBins_[d] - 1)
            );
        }

        //- Call op(bin) for every bin the box covers
        template<class BinOp>
        void forAllBins(const floatBox& box, const BinOp& op) const;

        //- Start again with no items (room for nItems) and one bin
        void clear(const label nItems);

        label index(const label i, const label j, const label k) const
        {
            return i + nBins_.x()*(j + nBins_.y()*k);
        }


public:

    // Constructors

        //- Construct empty
        sweptBoxGrid();


    // Member Functions

        //- Number of items, given and added
        label size() const
        {
            return boxes_.size();
        }

        //- Start again with nItems items 0, 1, ..., whose boxes boxOf(p)
        //  gives (asked once each, in order)
        template<class BoxOf>
        void reset(const label nItems, const BoxOf& boxOf);

        //- Free the storage kept between resets: no items, one bin
        void clearStorage();

        //- Add an item with this box, in place of an item added before
        //  (none if replaced < 0); returns its index
        label add(const boundBox& box, const label replaced = -1);

        //- Call pair(p, q) once for every pair p < q of given items whose
        //  boxes overlap
        template<class PairOp>
        void forAllOverlapping(const PairOp& pair) const;

        //- Items (given or added) whose boxes overlap the box, each once
        void overlapping(const boundBox& box, DynamicList<label>& items) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "sweptBoxGridTemplates.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
