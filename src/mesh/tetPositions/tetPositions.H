/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::tetPositions

Description
    Cartesian positions of particles on a static mesh from their barycentric
    coordinates, the same to the bit as particle::position(), at a fraction
    of its cost. On a moving mesh, or one whose topology changes,
    particle::position() itself.

Usage
    \verbatim
    const tetPositions tets(mesh);
    const tetPositions::pass position(tets);    // for one pass over many
    for (const parcelType& p : cloud)
    {
        const point x(position(p));
    }
    \endverbatim

SourceFiles
    tetPositions.C

See also
    Foam::SphereGather

\*---------------------------------------------------------------------------*/

#ifndef tetPositions_H
#define tetPositions_H

#include "particle.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class tetPositions Declaration
\*---------------------------------------------------------------------------*/

class tetPositions
{
    // Private data

        const polyMesh& mesh_;

        //- Points of face f from its tet base point, the base point again
        //  at the end: facePoints_[faceStart_[f] .. faceStart_[f + 1]).
        //  Each face's points in the order of its tet decomposition, so
        //  that a particle's tet is three reads instead of the face, its
        //  base point, a modulo and its owner cell looked up for every
        //  particle
        labelList faceStart_;
        labelList facePoints_;


public:

    // Constructors

        //- Construct for a mesh
        explicit tetPositions(const polyMesh& mesh);


    // Member Functions

        //- Positions of particles in a pass over many: the mesh's lists
        //  asked for once (valid while the mesh stays as it is)
        class pass
        {
            const tetPositions& tp_;
            const bool static_;
            const labelList& owner_;
            const pointField& points_;
            const vectorField& centres_;

        public:

            explicit pass(const tetPositions& tp)
            :
                tp_(tp),
                static_(!tp.mesh_.moving() && !tp.mesh_.topoChanging()),
                owner_(tp.mesh_.faceOwner()),
                points_(tp.mesh_.points()),
                centres_(tp.mesh_.cellCentres())
            {}

            //- Ask memory for the tables' entries of particle p's face and
            //  cell, a few particles before its position is asked for (the
            //  tables are of the mesh as constructed: none asked for once
            //  its topology may have changed)
            void prefetchFace(const particle& p) const
            {
                if (static_)
                {
                    __builtin_prefetch(&tp_.faceStart_[p.tetFace()]);
                    __builtin_prefetch(&owner_[p.tetFace()]);
                    __builtin_prefetch(&centres_[p.cell()]);
                }
            }

            //- Ask memory for the indices of particle p's points (reads
            //  its face's entry: prefetchFace's, a few particles after it)
            void prefetchPoints(const particle& p) const
            {
                if (static_)
                {
                    __builtin_prefetch
                    (
                        &tp_.facePoints_[tp_.faceStart_[p.tetFace()]]
                    );
                }
            }

            //- Position of particle p
            point operator()(const particle& p) const
            {
                if (!static_)
                {
                    return p.position();
                }

                const label* pts =
                    &tp_.facePoints_[tp_.faceStart_[p.tetFace()]];
                const label t = p.tetPt();
                const bool owned = owner_[p.tetFace()] == p.cell();

                // The tet's vertices as particle::stationaryTetGeometry has
                // them
                const point& centre = centres_[p.cell()];
                const point& base = points_[pts[0]];
                const point& vertex1 = points_[pts[owned ? t : t + 1]];
                const point& vertex2 = points_[pts[owned ? t + 1 : t]];
                const barycentric& c = p.coordinates();

                // barycentricTensor & barycentric, term by term in its order
                return point
                (
                    centre.x()*c.a() + base.x()*c.b()
                  + vertex1.x()*c.c() + vertex2.x()*c.d(),
                    centre.y()*c.a() + base.y()*c.b()
                  + vertex1.y()*c.c() + vertex2.y()*c.d(),
                    centre.z()*c.a() + base.z()*c.b()
                  + vertex1.z()*c.c() + vertex2.z()*c.d()
                );
            }
        };
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
