/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::WallLaws

Description
    The wall laws of collisionModel cohesiveHardSphere: one
    cohesiveHardSphereWallLaw for the walls dictionary and one for each
    per-patch override in use, the law of each wall patch, and the seed of
    the rough walls' deviates (each collision's drawn from its own stream,
    normalDeviates, so that a restart needs nothing kept).

    Without a walls dictionary there is no law: every wall is smooth and
    elastic, as the paper's. With one, patchInteractionModel
    cohesiveHardSphere must hand the tracking's wall hits to the model.

Usage
    In cohesiveHardSphereCoeffs:
    \verbatim
    walls
    {
        e           0.9;
        f           0.15;
        cohesion    hamakerContact;
        hamakerContactCoeffs { A 1e-19; E 2e11; nu 0.3; }
        deposition  off;
        roughness   0;                      // degrees
        seed        1;                      // with roughness
        patches { lowerWall { e 0.5; } }    // optional
    }
    \endverbatim

SourceFiles
    WallLaws.C

See also
    Foam::cohesiveHardSphereWallLaw
    Foam::CohesiveHardSphereWallInteraction

\*---------------------------------------------------------------------------*/

#ifndef WallLaws_H
#define WallLaws_H

#include "cohesiveHardSphereWallLaw.H"
#include "subModelBase.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class WallLaws Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class WallLaws
{
    // Private data

        //- The cloud
        const CloudType& cloud_;

        //- The laws, and the law of each patch (-1: smooth and elastic)
        PtrList<cohesiveHardSphereWallLaw> laws_;
        labelList patchLaw_;

        //- The seed of the rough walls' deviates (0 without rough walls)
        label roughnessSeed_;


    // Private Member Functions

        //- Read the walls dictionary of the model's coefficients
        void read(const subModelBase& model, const bool handOff);


public:

    // Constructors

        //- Construct for the model's coefficients; handOff: whether the
        //  patch interaction model hands the tracking's wall hits over
        WallLaws
        (
            const subModelBase& model,
            const CloudType& cloud,
            const bool handOff
        );

        //- No copy construct
        WallLaws(const WallLaws&) = delete;


    // Member Functions

        //- The laws
        const PtrList<cohesiveHardSphereWallLaw>& laws() const
        {
            return laws_;
        }

        //- The law of each patch (-1: smooth and elastic)
        const labelList& patchLaw() const
        {
            return patchLaw_;
        }

        //- The seed of the rough walls' deviates (0 without rough walls)
        label roughnessSeed() const
        {
            return roughnessSeed_;
        }

        //- Wall patches whose law deposits
        labelList depositingPatches() const;

        //- The wall patches
        labelList wallPatches() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "WallLaws.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
