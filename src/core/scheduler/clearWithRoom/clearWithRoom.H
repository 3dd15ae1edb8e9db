/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Function
    Foam::clearWithRoom

Description
    Empty a list that is refilled every step with about n entries, and give
    it room for them and a few more, so that the per-sphere lists hold
    about n entries each and a list that grows a little every step is not
    reallocated every step.

Usage
    \verbatim
    DynamicList<point> xEnd;
    clearWithRoom(xEnd, nSpheres);      // every step, before it is refilled
    forAll(spheres, i) { xEnd.append(end(spheres[i])); }
    \endverbatim

See also
    Foam::stepSpheres
    Foam::stepCollisions
    Foam::sweptBoxGrid

\*---------------------------------------------------------------------------*/

#ifndef clearWithRoom_H
#define clearWithRoom_H

#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class T, int SizeMin>
inline void clearWithRoom(DynamicList<T, SizeMin>& list, const label n)
{
    // DynamicList doubles its capacity whenever it outgrows it: a step that
    // appends one entry past the last step's size (an agglomerate made in
    // the step, a particle injected) would leave the list, and every list
    // beside it, twice as large for the rest of the run. Here the capacity
    // is set to n plus a thirty-second (and 16) whenever it has less than a
    // sixty-fourth to spare or more than a sixteenth
    list.clear();
    if (list.capacity() < n + n/64 + 16 || list.capacity() > n + n/16 + 16)
    {
        // Freed first: a resize would copy the old storage
        list.clearStorage();
        list.setCapacity(n + n/32 + 16);
    }
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
