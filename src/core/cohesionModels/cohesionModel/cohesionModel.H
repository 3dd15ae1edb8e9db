/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cohesionModel

Description
    Run-time selectable law for the cohesive impulse Jn,c of the cohesive
    hard-sphere collision model (Kosinski & Hoffmann 2010, Eq. 5): the
    time-integrated attraction between two spheres during one collision.
    A law knows nothing of clouds: it sees the pair's effective mass and
    radius and its normal approach speed only. The same laws serve the
    particle-wall contact (cohesiveHardSphereWallLaw), with the wall as a
    body of infinite mass and radius (m* = m, r* = r); their E and nu are
    then the wall's, and the particle's are given apart (particleMaterial).

    Selected by the keyword \c cohesion of cohesiveHardSphereCoeffs (or of
    its walls dictionary); the base holds the selected law's sub-dictionary
    <law>Coeffs, from which the law reads its coefficients once, in its
    constructor (as OpenFOAM's PairModel holds its coeffDict).

Usage
    In cohesiveHardSphereCoeffs, or its walls dictionary:
    \verbatim
    cohesion        hamakerContact;     // none | hamakerContact | hertzDMT | hertzJKR | constantImpulse
    hamakerContactCoeffs { A 1e-19; E 7e10; nu 0.16; }
    \endverbatim
    A caller, with coeffs that dictionary:
    \verbatim
    autoPtr<cohesionModel> law(cohesionModel::New(coeffs));
    const cohesionModel::impulse J = law->Jnc(mEff, rEff, nG0);  // nG0 > 0
    // J.Jnc [N s] >= 0; J.tc [s], 0 for a law without a duration;
    // J.frictionLoad [N s], or hardSphereLoad
    \endverbatim

SourceFiles
    cohesionModel.C
    cohesionModelNew.C

See also
    Foam::cohesionModels::noCohesion
    Foam::cohesionModels::hamakerContact
    Foam::cohesionModels::hertzDMT
    Foam::cohesionModels::constantImpulse
    Foam::cohesiveHardSphereLaw
    Foam::cohesiveHardSphereWallLaw
    doc/cohesion.md

\*---------------------------------------------------------------------------*/

#ifndef cohesionModel_H
#define cohesionModel_H

#include "dictionary.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"
#include "coeffReaders.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class cohesionModel Declaration
\*---------------------------------------------------------------------------*/

class cohesionModel
{
    // Private data

        //- The law's coefficients, <law>Coeffs; empty for a law without.
        //  A copy: the wall law selects from per-patch dictionaries that
        //  do not outlive its construction
        const dictionary coeffDict_;


    // Private Member Functions

        //- The sub-dictionary <law>Coeffs of coeffs; stops if it is missing
        static const dictionary& lawCoeffs
        (
            const dictionary& coeffs,
            const word& lawName
        );


public:

    // Static data

        //- Largest Tabor parameter for which rigid (DMT) adhesion holds
        //  (Johnson & Greenwood 1997: DMT below 0.1, JKR above 5)
        static constexpr scalar maxDMTTabor = 0.1;

        //- Smallest Tabor parameter for which deforming (JKR) adhesion holds
        static constexpr scalar minJKRTabor = 5;

        //- The magnitudes the laws accept, an order beyond the materials
        //  in use at either end: beyond them a value is a slip of units,
        //  and far beyond it the laws' arithmetic leaves the double range
        //  (sqr(E*) above 1e154 Pa, hertzDMT's speed unit below 1e-167 J)

            //- Young's modulus, gels to diamond: [1e3, 1e13] Pa
            static coeffReaders::range youngsModulusRange()
            {
                return coeffReaders::closed(1e3, 1e13);
            }

            //- Hamaker constant, 0 for none: 0 or [1e-25, 1e-16] J
            static coeffReaders::range hamakerRange()
            {
                return coeffReaders::zeroOr(1e-25, 1e-16);
            }

            //- Separation at contact, about an atom's: [1e-11, 1e-8] m
            static coeffReaders::range contactSeparationRange()
            {
                return coeffReaders::closed(1e-11, 1e-8);
            }

    //- The cohesive impulse of one collision
    struct impulse
    {
        //- Cohesive (attractive) normal impulse Jn,c >= 0 [N s]
        scalar Jnc;

        //- Duration over which the attraction acts [s]; 0 if the law has none
        scalar tc;

        //- The normal load's impulse that the friction acts against [N s]:
        //  Coulomb's f times it bounds the tangential impulse; the hard
        //  sphere's |Jn,a| + Jn,c (Eq. 7 with the cohesive load) where it
        //  is hardSphereLoad
        scalar frictionLoad;
    };

    //- impulse::frictionLoad of a law that leaves the load to the hard
    //  sphere
    static constexpr scalar hardSphereLoad = -1;


    //- Runtime type information
    TypeName("cohesionModel");

    //- The coefficients of a Hamaker adhesion, as its law's <law>Coeffs
    //  gives them
    struct hamakerCoeffs
    {
        //- Hamaker constant [J]
        scalar A;

        //- Effective Young's modulus of the contact [Pa] (contactModulus)
        scalar EEff;

        //- Surface separation at contact [m]
        scalar Dc;
    };


    //- Declare runtime constructor selection table
    declareRunTimeSelectionTable
    (
        autoPtr,
        cohesionModel,
        dictionary,
        (const dictionary& coeffs, const dictionary* particleMaterial),
        (coeffs, particleMaterial)
    );


    // Constructors

        //- Construct for a law that reads no coefficients
        cohesionModel() = default;

        //- Construct for the law named type, holding the sub-dictionary
        //  <type>Coeffs of coeffs (the dictionary that selected the law)
        cohesionModel(const dictionary& coeffs, const word& type);

        //- No copy construct
        cohesionModel(const cohesionModel&) = delete;

        //- No copy assignment
        void operator=(const cohesionModel&) = delete;


    // Selectors

        //- Select the law named by the keyword 'cohesion' in coeffs (the
        //  cohesiveHardSphereCoeffs dictionary, or its walls dictionary
        //  with the particles' material: a dictionary holding
        //  youngsModulus and poissonsRatio, read where a law needs them)
        static autoPtr<cohesionModel> New
        (
            const dictionary& coeffs,
            const dictionary* particleMaterial = nullptr
        );


    //- Destructor
    virtual ~cohesionModel() = default;


    // Access

        //- The law's coefficients dictionary, <law>Coeffs
        const dictionary& coeffDict() const
        {
            return coeffDict_;
        }


    // Member Functions

        //- Names of the laws that can be selected
        static wordList lawNames();

        //- A, E and nu (to E*, with particleMaterial: contactModulus) and
        //  Dc (default 0.2 nm, Israelachvili's) of coeffDict(), checked
        hamakerCoeffs readHamaker(const dictionary* particleMaterial) const;

        //- Effective Young's modulus of two spheres of one material,
        //  E* = [2 (1 - nu^2)/E]^-1 [Pa]
        static scalar effectiveModulus(const scalar E, const scalar nu);

        //- Effective Young's modulus of a law whose coefficients give E
        //  and nu: of a pair of particles of that material without
        //  particleMaterial, else of the wall of E, nu against the
        //  particle of particleMaterial's youngsModulus Ep and
        //  poissonsRatio nup, [(1 - nu^2)/E + (1 - nup^2)/Ep]^-1 [Pa]
        static scalar contactModulus
        (
            const scalar E,
            const scalar nu,
            const dictionary* particleMaterial
        );

        //- Tabor parameter (rEff w^2/(E*^2 Dc^3))^(1/3) of a Hamaker
        //  adhesion of constant A at contact separation Dc, with the work
        //  of adhesion w = A/(12 pi Dc^2)
        static scalar hamakerTabor
        (
            const scalar A,
            const scalar Dc,
            const scalar EEff,
            const scalar rEff
        );

        //- Cohesive impulse for a pair of effective mass mEff [kg] and
        //  effective radius rEff [m] whose normal approach speed is
        //  nG0 = n.(v1 - v2) > 0 [m/s]
        virtual impulse Jnc
        (
            const scalar mEff,
            const scalar rEff,
            const scalar nG0
        ) const = 0;

        //- Tabor parameter of the adhesion of a pair of effective radius
        //  rEff [m]; negative for a law without a surface-force adhesion
        virtual scalar taborParameter(const scalar rEff) const
        {
            return -1;
        }

        //- Whether the law's adhesion deforms the contact (JKR's, for Tabor
        //  parameters above minJKRTabor) rather than acting on a rigid one
        //  (DMT's, below maxDMTTabor)
        virtual bool deformingAdhesion() const
        {
            return false;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
