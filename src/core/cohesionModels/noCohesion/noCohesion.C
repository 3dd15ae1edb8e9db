/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "noCohesion.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{
    defineTypeNameAndDebug(noCohesion, 0);
    addToRunTimeSelectionTable(cohesionModel, noCohesion, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cohesionModels::noCohesion::noCohesion
(
    const dictionary&,
    const dictionary*
)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::cohesionModel::impulse Foam::cohesionModels::noCohesion::Jnc
(
    const scalar,
    const scalar,
    const scalar
) const
{
    return impulse{0, 0, hardSphereLoad};
}


// ************************************************************************* //
