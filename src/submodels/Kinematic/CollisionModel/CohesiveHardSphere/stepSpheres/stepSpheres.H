/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::stepSpheres

Description
    The step's given spheres, as the scheduler (stepCollisions) takes them:
    on a processor its own particles, on the master of a decomposed run
    every processor's, one block a processor. Each sphere is at the start
    of its straight path over the step, with its key (origProc, origId),
    where the tracking left it, and its processor and cell.

    unMirror() undoes the reflections of the tracking's wall hits, so that
    the spheres' paths are the unobstructed ones that the scheduler's wall
    law collides.

SourceFiles
    stepSpheres.C

See also
    Foam::stepCollisions
    Foam::CohesiveHardSphereWallInteraction

\*---------------------------------------------------------------------------*/

#ifndef stepSpheres_H
#define stepSpheres_H

#include "stepCollisions.H"
#include "labelPair.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class stepSpheres Declaration
\*---------------------------------------------------------------------------*/

class stepSpheres
{
public:

    // Public data

        //- Spheres at the start of their straight paths, their keys and
        //  where the tracking left them
        DynamicList<stepCollisions::sphere> spheres;
        DynamicList<labelPair> keys;
        DynamicList<point> xEnd;

        //- Processor and cell of each sphere
        DynamicList<label> procOf;
        DynamicList<label> cellOf;

        //- When in the step each new sphere appeared (injected in the
        //  step: deltaT less its age; read at the start of a case: 0), -1
        //  for the others
        DynamicList<scalar> appeared;

        //- Periodic images
        DynamicList<stepCollisions::image> images;

        //- Of this processor's spheres, found as they are gathered: their
        //  mass, largest radius and largest speed
        scalar mass = 0;
        scalar rMax = 0;
        scalar UMax = 0;

        //- Index of the first sphere of each processor, and the total
        labelList offsets;

        //- Spheres whose paths changed before the step's events: reflected
        //  at a wall by the tracking, or moved off an initial overlap (their
        //  outcome is applied even when no collision changes them)
        boolList pathChanged;


    // Member Functions

        //- Empty, with room for nSpheres
        void clear(const label nSpheres);

        //- No sphere's path changed
        void resetPathChanged();

        //- Undo the reflections of the tracking's wall hits (the hit
        //  spheres' keys, step fractions, points and wall normals): the
        //  latest of a sphere's reflections is undone first
        void unMirror
        (
            const UList<labelPair>& hitKeys,
            const UList<scalar>& fractions,
            const UList<point>& points,
            const UList<vector>& normals,
            const scalar dt
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
