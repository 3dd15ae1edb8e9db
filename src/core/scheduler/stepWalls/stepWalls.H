/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::stepWalls

Description
    The walls as the scheduler (stepCollisions) meets them: wall faces
    (plane, polygon, wall law, patch), their runs of nearly one plane, the
    source that gives each sphere the faces it may touch, and the geometry
    of a sphere's contact with them: a sphere hits a face when its surface
    (not its centre) reaches the face's plane at a point within the face
    polygon, widened by the sphere's radius; it tests a run's faces one by
    one only if it may reach their planes within the step (mayReach).

Usage
    \verbatim
    labelList faces(...);                   // indices into walls
    List<stepWalls::wallPlane> runs(stepWalls::groupWalls(walls, faces));
    if (stepWalls::mayReach(runs[0], x, U, r, deltaT)) { ... }
    \endverbatim

SourceFiles
    stepWalls.C

See also
    Foam::stepCollisions
    Foam::WallFaces

\*---------------------------------------------------------------------------*/

#ifndef stepWalls_H
#define stepWalls_H

#include "pointField.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class stepWalls Declaration
\*---------------------------------------------------------------------------*/

class stepWalls
{
public:

    // Public data types

        //- A wall face: its plane and polygon
        struct wallFace
        {
            point centre;

            //- Unit normal, pointing out of the domain
            vector normal;

            pointField points;

            //- Index of the face's wall law; -1: smooth and elastic
            label law;

            //- Index of the face's patch
            label patch;
        };

        //- A run of wall faces of nearly one plane, entries [start, end) of
        //  a list of faces: a sphere that cannot reach any of their planes
        //  in the step skips them all (a sphere near a flat wall sees many
        //  of its faces)
        struct wallPlane
        {
            //- The first face's centre and normal
            point origin;
            vector normal;

            //- Largest |n_f - normal| of the run's faces
            scalar tilt;

            //- Least (c_f - origin) & n_f of the run's faces
            scalar lowest;

            label start;
            label end;
        };

        //- Walls a sphere may touch: supplied by the cloud (or a test)
        class wallSource
        {
        public:

            virtual ~wallSource() = default;

            //- Wall faces (indices into walls()) sphere i may touch, in
            //  runs of nearly one plane
            virtual const labelUList& wallFaces(const label i) const = 0;

            //- The runs of wallFaces(i) (groupWalls' of them)
            virtual const UList<wallPlane>& wallPlanes(const label i) const
                = 0;

            //- Those of the given spheres 0 .. n-1 whose wallFaces are not
            //  empty, in order (a call each, not one a sphere, at a step's
            //  start)
            virtual const labelUList& nearWalls(const label n) const = 0;

            //- All wall faces
            virtual const List<wallFace>& walls() const = 0;

            //- Velocity of wall face w's surface at point x on it, along
            //  its plane (a wall that moves in place: a belt, a lid, a
            //  drum); at rest unless the source says otherwise
            virtual vector wallVelocity(const label w, const point& x) const
            {
                return Zero;
            }
        };


    // Static Member Functions

        //- Time at which a sphere of radius r whose centre is at signed
        //  height h over a wall plane (negative inside the domain) and moves
        //  at un along the outward normal touches it; 0 if it overlaps and
        //  approaches, -1 if never. Inline: it is the test of every wall
        //  face near a sphere.
        static scalar wallContactTime
        (
            const scalar h,
            const scalar un,
            const scalar r
        )
        {
            if (!(un > 0))
            {
                return -1;
            }

            const scalar gap = -(h + r);

            return gap <= 0 ? 0 : gap/un;
        }

        //- Whether point p of a face's plane lies within the face, widened
        //  by tol
        static bool withinFace
        (
            const point& p,
            const wallFace& w,
            const scalar tol
        );

        //- Whether a sphere of radius r at x moving at U may touch a face
        //  of the run within time T, as queueWall has it (approaching, with
        //  a gap it closes within T), bounded over the run's faces with a
        //  margin beyond round-off: false only if it touches none. Inline:
        //  the test of every sphere near a wall.
        static bool mayReach
        (
            const wallPlane& g,
            const point& x,
            const vector& U,
            const scalar r,
            const scalar T
        )
        {
            const scalar magU = mag(U);
            const scalar unMax = (U & g.normal) + magU*(g.tilt + 1e-12);
            if (!(unMax > 0))
            {
                return false;
            }
            const vector d(x - g.origin);
            const scalar magD = mag(d);
            const scalar hMax =
                (d & g.normal) + magD*g.tilt - g.lowest
              + 1e-9*(magD + r) + 1e-12*(mag(x) + mag(g.origin));
            const scalar gapMin = -(hMax + r);
            return gapMin <= unMax*T;
        }

        //- Order the faces (indices into walls) into runs of nearly one
        //  plane (a face joins the latest of the last eight runs whose
        //  first normal is within 1e-3 of its own), in their order
        //  otherwise, and give the runs
        static List<wallPlane> groupWalls
        (
            const UList<wallFace>& walls,
            labelList& faces
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
