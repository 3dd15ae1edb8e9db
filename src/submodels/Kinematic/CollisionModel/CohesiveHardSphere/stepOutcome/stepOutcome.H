/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::stepOutcome

Description
    What one step's events do to one processor's particles, by their index
    among the processor's given spheres: the parents that agglomerates
    replace, the particles whose velocity, spin and path changed, and the
    agglomerates to inject at a parent.

SourceFiles
    stepOutcome.H

\*---------------------------------------------------------------------------*/

#ifndef stepOutcome_H
#define stepOutcome_H

#include "stepCollisions.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class stepOutcome Declaration
\*---------------------------------------------------------------------------*/

struct stepOutcome
{
    //- Parents of agglomerates (indices of the processor's spheres)
    DynamicList<label> removed;

    //- Particles that collided: new velocity and spin, and the move to
    //  where the new path ends
    DynamicList<label> moved;
    DynamicList<vector> U;
    DynamicList<vector> omega;
    DynamicList<vector> displacement;

    //- Agglomerates to inject at a parent, and the move from there to the
    //  agglomerate's centre
    DynamicList<stepCollisions::sphere> agglomerates;
    DynamicList<label> parent;
    DynamicList<vector> toCentre;

    //- Empty
    void clear()
    {
        removed.clear();
        moved.clear();
        U.clear();
        omega.clear();
        displacement.clear();
        agglomerates.clear();
        parent.clear();
        toCentre.clear();
    }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
