/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cohesionModels::constantImpulse

Description
    A given cohesive impulse Jn,c [N s], the same for every collision: for
    tests and for calibrating against experiments or resolved simulations.

Usage
    In cohesiveHardSphereCoeffs, or its walls dictionary:
    \verbatim
    cohesion        constantImpulse;
    constantImpulseCoeffs
    {
        Jnc     1e-14;      // [N s], [0, 1]
    }
    \endverbatim

SourceFiles
    constantImpulse.C

See also
    Foam::cohesionModel

\*---------------------------------------------------------------------------*/

#ifndef constantImpulse_H
#define constantImpulse_H

#include "cohesionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{

/*---------------------------------------------------------------------------*\
                       Class constantImpulse Declaration
\*---------------------------------------------------------------------------*/

class constantImpulse
:
    public cohesionModel
{
    // Private data

        //- The cohesive impulse [N s]
        scalar Jnc_;


public:

    //- Runtime type information
    TypeName("constantImpulse");


    // Constructors

        //- Construct from the cohesiveHardSphereCoeffs dictionary
        constantImpulse
        (
            const dictionary& coeffs,
            const dictionary* particleMaterial
        );


    //- Destructor
    virtual ~constantImpulse() = default;


    // Member Functions

        //- The given impulse; no duration
        virtual impulse Jnc
        (
            const scalar mEff,
            const scalar rEff,
            const scalar nG0
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace cohesionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
