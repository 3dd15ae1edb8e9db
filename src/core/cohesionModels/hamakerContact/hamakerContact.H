/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cohesionModels::hamakerContact

Description
    The cohesive impulse of Kosinski & Hoffmann (2010), Eqs. 29-31: the
    Hamaker attraction of two spheres at the contact separation Dc,
        F = A rEff/(6 Dc^2),  with rEff = r* = r1 r2/(r1 + r2),
    acting for the Hertz contact duration
        tc = Ct (m*^2/(E*^2 rEff n.G0))^(1/5),
    so that Jn,c = tc F, which scales as (n.G0)^(-1/5).

    Ct = 1.43 is the paper's value. Johnson's Hertz duration of the whole
    impact (compression and recovery) has 2.87, twice as much: Ct is kept a
    coefficient so that either reading can be run. Both particles are of
    one material, so E* = E/(2 (1 - nu^2)); at a wall (m* = m, r* = r, the
    sphere-plane force A r/(6 Dc^2)) E and nu are the wall's and
    E* = [(1 - nu^2)/E + (1 - nup^2)/Ep]^-1 with the particle's Ep, nup.

Usage
    In cohesiveHardSphereCoeffs, or its walls dictionary:
    \verbatim
    cohesion        hamakerContact;
    hamakerContactCoeffs
    {
        A       1e-19;      // Hamaker constant [J], 0 or [1e-25, 1e-16]
        E       7e10;       // Young's modulus of the particles [Pa], [1e3, 1e13]
        nu      0.16;       // Poisson ratio [-], in (-1, 0.5)
        Dc      2e-10;      // surface separation at contact [m], [1e-11, 1e-8] (default)
        Ct      1.43;       // contact-time coefficient [-], [0.01, 100] (default)
    }
    \endverbatim

SourceFiles
    hamakerContact.C

See also
    Foam::cohesionModel
    Foam::cohesionModels::hertzDMT
    src/core/collisionLaw/model.md (Eqs. 29-31)

\*---------------------------------------------------------------------------*/

#ifndef hamakerContact_H
#define hamakerContact_H

#include "cohesionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cohesionModels
{

/*---------------------------------------------------------------------------*\
                       Class hamakerContact Declaration
\*---------------------------------------------------------------------------*/

class hamakerContact
:
    public cohesionModel
{
    // Private data

        //- Hamaker constant [J]
        scalar A_;

        //- Effective Young's modulus of the contact [Pa]
        scalar EEff_;

        //- Surface separation at contact [m]
        scalar Dc_;

        //- Contact-time coefficient [-]
        scalar Ct_;


public:

    //- Runtime type information
    TypeName("hamakerContact");


    // Constructors

        //- Construct from the cohesiveHardSphereCoeffs dictionary
        hamakerContact
        (
            const dictionary& coeffs,
            const dictionary* particleMaterial
        );


    //- Destructor
    virtual ~hamakerContact() = default;


    // Member Functions

        //- Effective Young's modulus of the contact [Pa]
        scalar EEff() const
        {
            return EEff_;
        }

        //- Jn,c = tc F (Eq. 31), with tc of Eq. 29
        virtual impulse Jnc
        (
            const scalar mEff,
            const scalar rEff,
            const scalar nG0
        ) const;

        //- Tabor parameter of the adhesion (hamakerTabor)
        virtual scalar taborParameter(const scalar rEff) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace cohesionModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
