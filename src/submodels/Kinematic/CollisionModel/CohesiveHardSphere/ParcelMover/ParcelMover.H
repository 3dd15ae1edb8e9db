/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::ParcelMover

Description
    Moves chosen parcels of a cloud by given displacements, outside the
    cloud's own tracking: the parcels whose paths a collision changed, to
    where their new paths end, and new agglomerates, from a parent to their
    centre. Each is tracked through the mesh along its displacement, across
    cyclic patches and, in a decomposed run, across processor patches to the
    neighbouring processor, with its state, as Cloud::move transfers
    parcels. A parcel that meets any other boundary stops there (a
    straight correction is not the place for a wall interaction) and is
    counted.

    move() is collective in a decomposed run.

Usage
    \verbatim
    ParcelMover<CloudType> mover(cloud);
    mover.add(p, xEnd - p.position());      // each parcel to move
    const label stopped = mover.move();     // on every processor
    \endverbatim

SourceFiles
    ParcelMover.C

See also
    Foam::CohesiveHardSphere
    Foam::AgglomerateInjector

\*---------------------------------------------------------------------------*/

#ifndef ParcelMover_H
#define ParcelMover_H

#include "DynamicList.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class ParcelMover Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ParcelMover
{
public:

    typedef typename CloudType::parcelType parcelType;


private:

    // Private data

        CloudType& cloud_;

        //- Parcels to move, and by how much
        DynamicList<parcelType*> parcels_;
        DynamicList<vector> displacements_;


public:

    // Constructors

        //- Construct for a cloud
        explicit ParcelMover(CloudType& cloud);


    // Member Functions

        //- Move parcel p by the displacement at the next move()
        void add(parcelType& p, const vector& displacement);

        //- Move every parcel added; returns how many stopped short at a
        //  boundary, over all processors
        label move();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ParcelMover.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
