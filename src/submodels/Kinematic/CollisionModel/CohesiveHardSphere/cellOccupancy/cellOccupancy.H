/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    The cloud's cell occupancy (its parcels cell by cell), for the
    collision model that moves, adds and removes parcels:
    - cellOccupancyKept<CloudType>::kept(cloud): whether the cloud keeps
      one. The cloud builds it for the models that ask and then rebuilds it
      every step, which costs the tracking a pass over the cloud; a serial
      run of cohesiveHardSphere only mends it for others, so it does not
      ask. A pointer to the protected member, formed in a class derived
      from the cloud, reads it on any cloud.
    - rebuildCellOccupancy(cloud): every cell's parcels anew.

SourceFiles
    cellOccupancy.H

\*---------------------------------------------------------------------------*/

#ifndef cellOccupancy_H
#define cellOccupancy_H

#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
struct cellOccupancyKept
:
    public CloudType
{
    static bool kept(const CloudType& cloud)
    {
        return (cloud.*&cellOccupancyKept::cellOccupancyPtr_).valid();
    }
};


template<class CloudType>
void rebuildCellOccupancy(CloudType& cloud)
{
    typedef typename CloudType::parcelType parcelType;

    List<DynamicList<parcelType*>>& occupancy = cloud.cellOccupancy();
    for (DynamicList<parcelType*>& cellParcels : occupancy)
    {
        cellParcels.clear();
    }
    for (parcelType& p : cloud)
    {
        occupancy[p.cell()].append(&p);
    }
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
