/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::rigidWallMotion

Description
    The motion of the surface of each wall patch of a static mesh, as one
    rigid body's: a translation V and a spin Omega about the patch's centre
    c, so that its surface moves at V + Omega x (x - c) at any point x on
    it, along the face there (a normal part would move the face, which
    stays in place). A belt or a lid is a translation; a turntable, a
    rotating drum or a rotating shaft (rotatingWallVelocity) a spin.

    It is taken from the carrier's velocity on the patch where the flow's
    condition there is a fixed value (noSlip, movingWallVelocity,
    rotatingWallVelocity, fixedValue: the fluid's no-slip value, as
    OpenFOAM's PairCollision takes a wall's velocity), at every step, over
    all processors: the least-squares rigid motion of the faces' velocities
    along their planes. Faces that move as one velocity to 1e-9 of the
    patch's largest are a translation exactly, at one reduction a step; a
    patch whose faces depart from the rigid motion by more than 1e-6 of its
    largest velocity (a flow profile on a wall) stops the run. A wall under
    any other condition (zeroGradient, inletOutlet: the flow crosses it) is
    at rest. A motion the faces cannot show (a spin about the axis of a
    patch of faces on one line, a normal velocity of a flat patch) is none.

    A spin's periodic images across a cyclic patch must move as it does:
    the cyclic translations must lie along its axis (a drum periodic along
    its length), or the run stops.

Usage
    \verbatim
    rigidWallMotion motion(mesh, tracked);      // tracked: patches with a law
    motion.update(U);                           // at each step, every processor
    const vector Uw(motion.velocity(patchi, contactPoint, faceNormal));
    \endverbatim

SourceFiles
    rigidWallMotion.C

See also
    Foam::WallFaces

\*---------------------------------------------------------------------------*/

#ifndef rigidWallMotion_H
#define rigidWallMotion_H

#include "volFields.H"
#include "RectangularMatrix.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class rigidWallMotion Declaration
\*---------------------------------------------------------------------------*/

class rigidWallMotion
{
    // Private data

        const polyMesh& mesh_;

        //- The patches whose motion is taken (the others are at rest)
        boolList tracked_;

        //- Each patch's centre (the mean of its face centres) and length
        //  (their rms distance from it), over all processors
        List<point> centre_;
        scalarList length_;

        //- Each tracked patch's pseudo-inverse of the least squares'
        //  normal matrix, for (V, L Omega)
        List<RectangularMatrix<scalar>> inverse_;

        //- The cyclic translations (a spin's images must move alike)
        List<vector> translations_;

        //- Each tracked patch's face normals (a static mesh's), and its
        //  faces' velocities along them at the last update
        List<vectorField> normals_;
        List<vectorField> along_;

        //- Each patch's translation and spin
        List<vector> velocity_;
        List<vector> spin_;


    // Private Member Functions

        //- Velocity u along a plane of normal n
        static vector alongPlane(const vector& u, const vector& n)
        {
            return u - (u & n)*n;
        }

        //- A face's velocity at x along its plane of normal n, of the
        //  patch's motion (V, Omega)
        vector along
        (
            const label patchi,
            const vector& V,
            const vector& Omega,
            const point& x,
            const vector& n
        ) const
        {
            return alongPlane(V + (Omega ^ (x - centre_[patchi])), n);
        }

        //- Stop if patch patchi's spin is not alike in its periodic images
        void checkImages(const label patchi) const;


public:

    // Constructors

        //- Construct for a static mesh and the patches whose motion is
        //  taken; every processor
        rigidWallMotion(const polyMesh& mesh, const boolList& tracked);


    // Member Functions

        //- At a step's start, every processor: each tracked patch's motion
        //  from the carrier's velocity U on it (or stop)
        void update(const volVectorField& U);

        //- Whether patch patchi's surface moves
        bool moves(const label patchi) const
        {
            return velocity_[patchi] != vector::zero
                || spin_[patchi] != vector::zero;
        }

        //- Patch patchi's translation (of its centre) and spin
        const vector& velocity(const label patchi) const
        {
            return velocity_[patchi];
        }

        const vector& spin(const label patchi) const
        {
            return spin_[patchi];
        }

        //- Velocity of patch patchi's surface at x, along the face's
        //  plane of normal n
        vector velocity
        (
            const label patchi,
            const point& x,
            const vector& n
        ) const
        {
            return along(patchi, velocity_[patchi], spin_[patchi], x, n);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
