/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ReferralRange.H"

#ifdef __GLIBC__
    #include <malloc.h>
#endif

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::ReferralRange<CloudType>::build
(
    const scalar range,
    WallFaces<CloudType>& walls,
    stepCollisions& step
)
{
    Info<< "    cohesiveHardSphere: neighbour range " << range << " m" << endl;

    // Images are of the nearest period only
    for (const vector& t : periods_.translations())
    {
        if (range > 0.5*mag(t))
        {
            WarningInFunction
                << "The neighbour range " << range << " m exceeds half the"
                << " periodic length " << mag(t) << " m: particles move so far"
                << " in a step that contacts with images beyond the nearest"
                << " period can be missed. Reduce deltaT." << endl;
            break;
        }
    }

    // The old lists and the scheduler's storage first: the build's octrees
    // would meet them at the peak (the storage is allocated again in the
    // step)
    il_.clear();
    step.clearStorage();
    il_.reset
    (
        new InteractionLists<parcelType>
        (
            cloud_.mesh(),
            range,
            false,
            cloud_.U().name()
        )
    );
    range_ = range;

    List<stepCollisions::wallFace> faces;
    labelListList cellFaces;
    walls.local(*il_, range_, faces, cellFaces);

    // Only the referral of particles is used from here on, which reads ril,
    // cellMap and the cells to distribute. The cell-pair and wall-face
    // lists (tens of MB at 14 cells' range on a 40 000-cell mesh) would
    // stay for the run, and freeing one alone gives little back: the build
    // made them cell by cell, interleaved (the lists are this model's own,
    // not const)
    InteractionLists<parcelType>& il = il_();
    const_cast<labelListList&>(il.dil()).clear();
    const_cast<labelListList&>(il.dwfil()).clear();
    const_cast<labelListList&>(il.rwfil()).clear();
    const_cast<labelListList&>(il.rwfilInverse()).clear();
    const_cast<labelListList&>(il.rilInverse()).clear();
    const_cast<List<referredWallFace>&>(il.referredWallFaces()).clear();
#ifdef __GLIBC__
    // Give back the octrees' and those lists' memory (in many small blocks
    // that glibc would otherwise keep)
    malloc_trim(0);
#endif

    walls.distribute(faces, cellFaces);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ReferralRange<CloudType>::ReferralRange
(
    const CloudType& cloud,
    const periodicTranslations& periods
)
:
    cloud_(cloud),
    periods_(periods),
    il_(),
    range_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::ReferralRange<CloudType>::update
(
    scalar rMax,
    scalar UMax,
    const scalar dt,
    WallFaces<CloudType>& walls,
    stepCollisions& step
)
{
    // Reach within the step: contact plus both particles' paths, doubled
    // for paths changed by collisions; the same on every processor
    reduce(rMax, maxOp<scalar>());
    reduce(UMax, maxOp<scalar>());
    const scalar reach = 2*rMax + 4*UMax*dt;
    if (rMax > 0 && (!il_.valid() || reach > range_))
    {
        // Particles pick up the fluid's speed: allow for it at once rather
        // than rebuild as they do. Headroom, so that the lists are not
        // rebuilt every few steps: half as much again on the radii (they
        // grow as particles agglomerate) and on the particles' paths beyond
        // the fluid's, a fifth on the paths the fluid's speed bounds (what
        // the drag gives the particles; the cell pairs InteractionLists
        // builds grow as the square of the range in a plane)
        const scalar UFluid = gMax(mag(cloud_.U())().primitiveField());
        const scalar paths = 4*UMax*dt;
        const scalar fluidPaths = 4*UFluid*dt;
        build
        (
            1.5*2*rMax + 1.2*max(paths, fluidPaths)
          + 0.3*max(paths - fluidPaths, scalar(0)),
            walls,
            step
        );
    }
}


// ************************************************************************* //
