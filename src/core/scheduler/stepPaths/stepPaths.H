/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::stepPaths

Description
    The spheres of one time step and their straight paths, and the queue of
    the contacts those paths come to, in time order: the half of the
    hard-sphere event scheme that finds contacts (stepCollisions, derived
    from it, collides them).

    Each sphere moves in a straight line from its start-of-step position
    until it collides. The instant of contact of a pair is solved from the
    pair's relative motion, |d + w t| = r1 + r2 (contactTime); a sphere
    whose path changes has its next contacts solved again from then on.

    Candidates come from a sweptBoxGrid of the boxes the spheres sweep in
    the step, in a frame that moves at their mean velocity, that of the
    previous step's spheres (spheres that travel together sweep short boxes
    there; a contact is the same in any frame); a sphere whose
    path changes adds its new box, so a path bent by a collision meets
    every sphere it can reach.

    Positions are kept in frames: an image (index, shift) of a sphere is the
    sphere seen at x_index + shift (a periodic image across a cyclic patch);
    images given at the start are in the grid like spheres, and a sphere
    with images also looks for partners around them. An agglomerate lives
    in the frame of its first parent; references to a parent are redirected
    to it.

    Walls are planes of wall faces (stepWalls): a sphere touches a wall
    face when its surface (not its centre) reaches the face's plane at a
    point within the face polygon, widened by the sphere's radius. A
    sphere's wall faces come in runs of nearly one plane (groupWalls): it
    tests a run's faces one by one only if it may reach their planes within
    the step (mayReach).

    Deposits are immovable spheres: given ones (fixed in earlier steps) and
    those fixed in the step (fix), which the spheres whose paths may meet
    them are queued against at once.

    Each sphere carries a key unique over all processors (origProc,
    origId); an agglomerate has the smallest key of its parents, and
    origin() names the given sphere of that key, so that the agglomerate
    is put into the cloud in one place whatever the order of the spheres.
    The keys also make the step independent of that order (of the split
    that gathered the spheres): a pair's contact is solved and collided
    from the sphere of the smaller key, with the other at its shift, and
    events at one time go in the order of their keys (a wall face's or a
    deposit's: a key of its centre, which no numbering of faces changes).

SourceFiles
    stepPaths.C

\*---------------------------------------------------------------------------*/

#ifndef stepPaths_H
#define stepPaths_H

#include "cohesiveHardSphereLaw.H"
#include "sweptBoxGrid.H"
#include "stepWalls.H"
#include "DynamicList.H"
#include "pointField.H"

#include <queue>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class stepPaths Declaration
\*---------------------------------------------------------------------------*/

class stepPaths
{
public:

    // Public data types

        typedef cohesiveHardSphereLaw::sphere sphere;

        //- A sphere seen at its position plus shift
        struct image
        {
            label index;
            vector shift;
        };

        //- The walls' types (stepWalls)
        typedef stepWalls::wallFace wallFace;
        typedef stepWalls::wallPlane wallPlane;
        typedef stepWalls::wallSource wallSource;

        //- A pair the broad phase offered at the start: a with b seen at
        //  x_b + shift
        struct candidate
        {
            label a;
            label b;
            vector shift;
        };


protected:

    // Protected data types

        //- A contact of sphere a: with sphere b, seen at its position +
        //  shift (a pair has a the smaller key), a wall face or a deposit
        struct event
        {
            scalar time;
            label a;
            label b;                // -1 for a wall or a deposit
            label wall;
            label fixed;            // the deposit, or -1
            vector shift;
            label versionA;
            label versionB;
            labelPair keyA;
            labelPair keyB;         // of the face's or deposit's centre

            //- Earliest first; ties by the keys, which no order of the
            //  spheres, faces or deposits changes
            bool operator>(const event& other) const
            {
                if (time != other.time) return time > other.time;
                if (keyA != other.keyA) return other.keyA < keyA;
                if (keyB != other.keyB) return other.keyB < keyB;
                if (wall != other.wall) return wall > other.wall;
                if (fixed != other.fixed) return fixed > other.fixed;
                if (a != other.a) return a > other.a;
                return b > other.b;
            }
        };


    // Protected data

        const wallSource& source_;

        //- Step length [s]
        scalar deltaT_;

        //- Number of spheres given at the start
        label nStart_;

        //- Velocity of the frame in which the grid holds the swept boxes
        vector gridU_;

        //- The mean velocity of the last step's spheres (its frame), and
        //  whether there was a step
        vector lastMeanU_;
        bool stepped_;

        //- States; position x at time tLast_
        DynamicList<sphere> spheres_;
        DynamicList<scalar> tLast_;
        DynamicList<label> version_;
        DynamicList<label> nCollided_;

        //- Agglomerate that replaced a sphere (-1: alive); it is in the
        //  frame of its first parent
        DynamicList<label> successor_;

        //- Parents of the spheres made in the step (sphere nStart_ + k at
        //  k), and the shift of the second parent in the first's frame
        DynamicList<labelPair> parents_;
        DynamicList<vector> parentShift_;

        //- The given sphere whose frame and walls a sphere uses
        DynamicList<label> host_;

        //- Key of each sphere
        DynamicList<labelPair> key_;

        //- The last partner and time of each sphere (no re-collision of a
        //  pair the law left approaching, as with agglomeration off)
        DynamicList<label> lastPartner_;
        DynamicList<scalar> lastTime_;

        //- The last wall face and time of each sphere's wall collision (no
        //  re-collision with the wall's plane that the law left it on)
        DynamicList<label> lastWall_;
        DynamicList<scalar> lastWallTime_;

        //- Deposits: the given ones, then those of the step; their patches,
        //  and when in the step the new ones were fixed
        DynamicList<sphere> fixed_;
        DynamicList<label> fixedPatch_;
        DynamicList<scalar> fixedTime_;
        label nFixedStart_;

        //- Spheres fixed as deposits in the step
        DynamicList<bool> deposited_;

        //- Items of the grid: the given spheres (implicit: item i is sphere
        //  i), then in items_ their images, the given deposits (index
        //  -1 - deposit), the spheres whose paths changed and the new
        //  deposits
        DynamicList<image> items_;

        //- The images of each given sphere, a chain through items_ in
        //  their order: firstImage_[i] (-1: none), then nextImage_[k] for
        //  the image items_[k]
        DynamicList<label> firstImage_;
        DynamicList<label> nextImage_;

        //- Broad phase over the items' swept boxes
        sweptBoxGrid grid_;

        //- The item of each sphere's latest changed path (-1: none)
        DynamicList<label> pathItem_;

        std::priority_queue<event, std::vector<event>, std::greater<event>>
            queue_;


    // Protected Member Functions

        //- Position of sphere i at time t
        point positionAt(const label i, const scalar t) const
        {
            return spheres_[i].x + spheres_[i].U*(t - tLast_[i]);
        }

        //- Item p of the grid
        image item(const label p) const
        {
            return p < nStart_ ? image{p, Zero} : items_[p - nStart_];
        }

        //- Follow successors to the live sphere, adding their shifts
        void resolve(label& i, vector& shift) const;

        //- Box of a sphere of radius r swept straight from x0 to x1
        static boundBox sweptBox
        (
            const point& x0,
            const point& x1,
            const scalar r
        )
        {
            const vector rr(r, r, r);
            return boundBox(min(x0, x1) - rr, max(x0, x1) + rr);
        }

        //- Box that sphere i sweeps from time t to the end of the step, in
        //  the grid's frame
        boundBox pathBox(const label i, const scalar t) const
        {
            // In the frame moving at gridU_: contact is frame-independent,
            // and spheres that move together sweep short boxes there
            return sweptBox
            (
                positionAt(i, t) - gridU_*t,
                positionAt(i, deltaT_) - gridU_*deltaT_,
                spheres_[i].r
            );
        }

        //- Box of deposit d from time t to the end of the step, in the
        //  grid's frame
        boundBox fixedBox(const label d, const scalar t) const;

        //- The live spheres that sphere i may meet from time t on (given or
        //  made in the step)
        void neighboursOf
        (
            const label i,
            const scalar t,
            DynamicList<image>& nbrs
        ) const;

        //- Queue the next contact of i with b seen at x_b + shift, from t
        void queuePair
        (
            const label i,
            const label b,
            const vector& shift,
            const scalar t
        );

        //- Queue the next contacts of sphere i, from time t
        void queueAll(const label i, const scalar t);

        //- Queue the next wall contact of sphere i with wall w, from t
        void queueWall(const label i, const label w, const scalar t);

        //- Queue the next contacts of sphere i with the wall faces it may
        //  touch, from t
        void queueWalls(const label i, const scalar t);

        //- Queue the contact of sphere i with deposit d seen at
        //  x_d + shift, from t
        void queueFixed
        (
            const label i,
            const label d,
            const vector& shift,
            const scalar t
        );

        //- Take the spheres of a step of length deltaT (the storage of
        //  spheres and keys in exchange for their own), their images and
        //  the deposits, and queue every contact of their straight paths;
        //  the broad phase's pairs to candidates unless null
        void start
        (
            const scalar deltaT,
            DynamicList<sphere>& spheres,
            DynamicList<labelPair>& keys,
            const UList<image>& images,
            const UList<sphere>& deposits,
            const labelUList& depositPatches,
            DynamicList<candidate>* candidates
        );

        //- Whether the queued event is still the spheres' next
        bool current(const event& ev) const
        {
            return
                successor_[ev.a] < 0
             && version_[ev.a] == ev.versionA
             && (
                    ev.b < 0
                 || (successor_[ev.b] < 0 && version_[ev.b] == ev.versionB)
                );
        }

        //- Replace spheres a and b by their agglomerate from t (b seen at
        //  x_b + shift in a's frame), its contacts queued
        void agglomerate
        (
            const label a,
            const label b,
            const vector& shift,
            const scalar t,
            const sphere& merged
        );

        //- Sphere a off on a new path from t (its state set): its contacts
        //  requeued
        void setOff(const label a, const scalar t);

        //- Fix sphere a where it is at t, at rest, a deposit of the patch;
        //  the spheres that may meet it are queued against it
        void fix(const label a, const scalar t, const label patch);


public:

    // Constructors

        //- Construct for the walls; start() takes the spheres of each step
        //  (the lists are kept for their storage)
        explicit stepPaths(const wallSource& source);


    // Static Member Functions

        //- Time at which spheres at separation d (centre 1 to centre 2)
        //  with relative velocity w = U2 - U1 come to centre distance sigma
        //  while approaching; 0 if they overlap and approach, -1 if never.
        //  Inline: it is the test of every candidate pair.
        static scalar contactTime
        (
            const vector& d,
            const vector& w,
            const scalar sigma
        )
        {
            const scalar b = d & w;

            if (!(b < 0))
            {
                return -1;
            }

            const scalar c = magSqr(d) - sqr(sigma);

            if (c <= 0)
            {
                return 0;
            }

            const scalar disc = sqr(b) - magSqr(w)*c;

            if (disc < 0)
            {
                return -1;
            }

            // The smaller root, in the form that does not cancel
            return c/(-b + sqrt(disc));
        }


    // Member Functions

        //- Give the storage of the step's spheres and keys to the next
        //  step's (emptied, their own freed), so that one buffer of each
        //  serves every step; the step's results are then gone
        void recycle
        (
            DynamicList<sphere>& spheres,
            DynamicList<labelPair>& keys
        );

        //- Free the storage kept between steps (the next step allocates
        //  it again); the step's results are then gone
        void clearStorage();

        //- Number of spheres: given ones first, then those made in the step
        label size() const
        {
            return spheres_.size();
        }

        //- Sphere i at the end of the step (position in its frame)
        sphere final(const label i) const;

        //- Whether sphere i exists at the end of the step, in flight
        bool alive(const label i) const
        {
            return successor_[i] < 0 && !deposited_[i];
        }

        //- The deposits, the given ones first; their patches and when in
        //  the step the new ones were fixed (from index nGivenDeposits())
        const DynamicList<sphere>& deposits() const
        {
            return fixed_;
        }

        const DynamicList<label>& depositPatches() const
        {
            return fixedPatch_;
        }

        scalar depositTime(const label d) const
        {
            return fixedTime_[d - nFixedStart_];
        }

        label nGivenDeposits() const
        {
            return nFixedStart_;
        }

        //- Whether sphere i collided in the step
        bool changed(const label i) const
        {
            return version_[i] > 0;
        }

        //- The given sphere of the smallest key behind sphere i, and the
        //  shift of its frame in i's frame
        image origin(const label i) const;

        //- Key of sphere i
        const labelPair& key(const label i) const
        {
            return key_[i];
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
