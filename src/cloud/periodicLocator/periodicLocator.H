/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::periodicLocator

Description
    Finds the cell of a point that may lie outside the mesh across a
    translational cyclic patch: the point itself or one of its periodic
    images (every combination of the mesh's independent translations).

SourceFiles
    periodicLocator.C

\*---------------------------------------------------------------------------*/

#ifndef periodicLocator_H
#define periodicLocator_H

#include "polyMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class periodicLocator Declaration
\*---------------------------------------------------------------------------*/

class periodicLocator
{
    // Private data

        const polyMesh& mesh_;

        //- Translations that map a point onto a periodic image
        List<vector> translations_;


public:

    // Constructors

        //- Construct for a mesh; stops on rotational cyclic patches
        explicit periodicLocator(const polyMesh& mesh);


    // Member Functions

        //- The translations onto periodic images (both signs)
        const List<vector>& translations() const
        {
            return translations_;
        }

        //- Move x onto its image inside the mesh and return its cell;
        //  -1 (x unchanged) if neither x nor an image is inside
        label locate(point& x) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
