/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::Deposits

Description
    The deposits of collisionModel cohesiveHardSphere: particles that a
    wall law with deposition on captured, fixed where they touched (on the
    wall, or on an earlier deposit of the same patch) and out of the cloud.
    They are kept on every processor, given to each step's scheduler as
    immovable spheres, counted by patch (number and mass), listed as they
    are fixed in deposits.dat beside collisions.dat, and kept in the
    model's output properties, so that a restarted run continues them.

SourceFiles
    Deposits.C

See also
    Foam::stepCollisions
    Foam::cohesiveHardSphereWallLaw

\*---------------------------------------------------------------------------*/

#ifndef Deposits_H
#define Deposits_H

#include "stepCollisions.H"
#include "subModelBase.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class Deposits Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class Deposits
{
    // Private data

        //- The cloud
        const CloudType& cloud_;

        //- The deposits, and the patch each grew on
        DynamicList<stepCollisions::sphere> deposits_;
        DynamicList<label> patch_;

        //- The step's new deposits and when in the step they were fixed
        DynamicList<stepCollisions::sphere> new_;
        DynamicList<label> newPatch_;
        DynamicList<scalar> newTime_;

        //- Cumulative depositions and deposited mass, by patch
        labelList patchDepositions_;
        scalarList patchDepositedMass_;

        //- deposits.dat: time, patch, position, diameter (master)
        autoPtr<OFstream> file_;


public:

    // Constructors

        //- Construct with the deposits of the run this one continues
        Deposits(const subModelBase& model, const CloudType& cloud);

        //- No copy construct
        Deposits(const Deposits&) = delete;


    // Member Functions

        //- The deposits, and the patch of each
        const DynamicList<stepCollisions::sphere>& spheres() const
        {
            return deposits_;
        }
        const DynamicList<label>& patches() const
        {
            return patch_;
        }

        //- Cumulative depositions and deposited mass, by patch
        const labelList& patchDepositions() const
        {
            return patchDepositions_;
        }
        const scalarList& patchDepositedMass() const
        {
            return patchDepositedMass_;
        }

        //- List the deposits in dir/deposits.dat (master)
        void listIn(const fileName& dir);

        //- The deposits the step fixed (master, in a decomposed run)
        void take(const stepCollisions& step);

        //- Add the step's new deposits on every processor, and list them
        //  (collective)
        void add(const scalar dt);

        //- Keep the deposits in the model's properties
        void writeProperties(subModelBase& model) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "Deposits.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
