/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::periodicTranslations

Description
    The translations that map a point onto its periodic images across the
    mesh's translational cyclic patches (every combination of the mesh's
    independent translations, over all processors). Rotational cyclic
    patches are refused: the cohesive hard-sphere model's images are
    translations.

Usage
    \verbatim
    const periodicTranslations periodic(mesh);
    for (const vector& t : periodic.translations())
    {
        const point image(x + t);
    }
    \endverbatim

SourceFiles
    periodicTranslations.C

See also
    Foam::CohesiveHardSphere
    Foam::RandomNonOverlappingInjection

\*---------------------------------------------------------------------------*/

#ifndef periodicTranslations_H
#define periodicTranslations_H

#include "polyMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class periodicTranslations Declaration
\*---------------------------------------------------------------------------*/

class periodicTranslations
{
    // Private data

        //- Translations that map a point onto a periodic image
        List<vector> translations_;


public:

    // Constructors

        //- Construct for a mesh; stops on rotational cyclic patches
        explicit periodicTranslations(const polyMesh& mesh);


    // Member Functions

        //- The translations onto periodic images (both signs)
        const List<vector>& translations() const
        {
            return translations_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
