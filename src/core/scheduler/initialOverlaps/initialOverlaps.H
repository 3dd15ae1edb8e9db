/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::initialOverlaps

Description
    Spheres that overlap where they start: the pairs, periodic images
    included, of which at least one sphere is new (injected in the step, or
    read at the start of a case), whose centres are closer than the sum of
    their radii by more than round-off (a relative 1e-9) at the instant
    both exist, the later of their appearances within the step (each sphere
    on its straight path over the step; a new sphere's path before it
    appeared is the model's extrapolation, not where it was). A cloud that
    starts overlapping is nearly always a set-up error (a table in the
    wrong units, a seeding bug, a reused positions file).

    find() gives the pairs; coincident() tells a pair whose centres are one
    point (no normal: an error whatever is done with overlaps); separate()
    moves the spheres of each pair apart along their centre line to
    contact, each pair's centre of mass kept, until no pair of new spheres
    overlaps.

Usage
    \verbatim
    // appeared[i]: when in the step sphere i appeared, -1 if not new
    List<initialOverlaps::overlap> pairs
    (
        initialOverlaps::find(spheres, images, appeared, deltaT)
    );
    vectorField moved(spheres.size(), Zero);
    initialOverlaps::separate(spheres, images, appeared, deltaT, moved);
    \endverbatim

SourceFiles
    initialOverlaps.C

See also
    Foam::stepCollisions
    Foam::sweptBoxGrid

\*---------------------------------------------------------------------------*/

#ifndef initialOverlaps_H
#define initialOverlaps_H

#include "stepCollisions.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class initialOverlaps Declaration
\*---------------------------------------------------------------------------*/

class initialOverlaps
{
public:

    // Public data types

        //- Spheres a and b (seen at x_b + shift) overlapping by depth [m]
        //  at time t of the step, when both exist
        struct overlap
        {
            label a;
            label b;
            vector shift;
            scalar t;
            scalar depth;
        };


    // Static data

        //- Relative overlap below which spheres touch (round-off)
        static constexpr scalar tolerance = 1e-9;

        //- Passes of separate() before it gives up
        static const label maxPasses = 1000;


    // Static Member Functions

        //- The overlapping pairs of which at least one sphere is new, in
        //  order of a, then b; spheres at x + U t (t from the step's start,
        //  of length deltaT), appeared: when each new sphere appeared in the
        //  step, -1 for the others
        static List<overlap> find
        (
            const UList<stepCollisions::sphere>& spheres,
            const UList<stepCollisions::image>& images,
            const UList<scalar>& appeared,
            const scalar deltaT
        );

        //- Centre of sphere i at time t of the step
        static point centre
        (
            const stepCollisions::sphere& s,
            const scalar t
        )
        {
            return s.x + s.U*t;
        }

        //- Whether the pair's centres are one point
        static bool coincident
        (
            const UList<stepCollisions::sphere>& spheres,
            const overlap& o
        );

        //- Move the spheres of the overlapping pairs apart to contact along
        //  their centre lines at the time of their overlap (their whole
        //  paths shifted), each pair's centre of mass kept, adding each
        //  sphere's displacement to moved; returns the passes it took (0:
        //  none overlapped), or -1 if pairs still overlap after maxPasses
        static label separate
        (
            UList<stepCollisions::sphere>& spheres,
            const UList<stepCollisions::image>& images,
            const UList<scalar>& appeared,
            const scalar deltaT,
            UList<vector>& moved
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
