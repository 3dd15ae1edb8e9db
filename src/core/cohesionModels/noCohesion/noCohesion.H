/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cohesionModels::noCohesion

Description
    No cohesion: Jn,c = 0, which leaves the classic hard-sphere model of
    Crowe et al.

Usage
    In cohesiveHardSphereCoeffs, or its walls dictionary (no coefficients):
    \verbatim
    cohesion        none;
    \endverbatim

SourceFiles
    noCohesion.C

See also
    Foam::cohesionModel

\*---------------------------------------------------------------------------*/

#ifndef noCohesion_H
#define noCohesion_H

#include "cohesionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{

/*---------------------------------------------------------------------------*\
                         Class noCohesion Declaration
\*---------------------------------------------------------------------------*/

class noCohesion
:
    public cohesionModel
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        //- Construct from the cohesiveHardSphereCoeffs dictionary
        noCohesion
        (
            const dictionary& coeffs,
            const dictionary* particleMaterial
        );


    //- Destructor
    virtual ~noCohesion() = default;


    // Member Functions

        //- Zero impulse, zero duration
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
