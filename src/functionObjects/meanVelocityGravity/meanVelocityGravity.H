/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::functionObjects::meanVelocityGravity

Group
    grpFieldFunctionObjects

Description
    Holds the volume-averaged velocity of a periodic flow at Ubar, as the
    fvOption meanVelocityForce does, through the gravitational acceleration
    g: for solvers that apply g to the fluid but no fvOptions, such as
    DPMFoam of v1912 (its UcEqn has no fvOptions term, and g enters it as
    rAUcf*(g & Sf)). A uniform body force g on the fluid is a mean pressure
    gradient, -dp/dx/rho = g: meanVelocityForce's "pressure gradient".

    After every step (execute) the velocity's volume average along Ubar,
    <U>, is set back to |Ubar| by adding the difference uniformly to U, and
    that difference over the step, (|Ubar| - <U>)/deltaT, is added to g
    along Ubar: the force that would have kept the mean over the step.
    Where the solver's diagonal coefficient A is larger than 1/deltaT
    (backward's 1.5/deltaT, the viscous and the semi-implicit drag parts),
    g reaches the force the flow needs over a few steps, geometrically,
    rather than in one; <U> is Ubar after every step.
    The solver writes its fields before the function objects execute, so
    a written U is the one before that step's correction.

    The particles feel g only through a gravity (or buoyancy) force in the
    cloud's particleForces: without one they are driven by the fluid alone,
    as under a real pressure gradient except for its negligible force on
    the particle volume.

    g starts from constant/g and, on a restart, from the value saved with
    the function object's state at the restart time, saved after the
    written step's correction. A restart of a run that corrected (its state
    says 'corrected') corrects the U it reads, which that run wrote before
    its correction (a run executes no function object at its start time),
    so that it continues as that run did. Written every step to
    postProcessing/<name>/<startTime>/meanVelocity.dat: time, <U> before the
    correction and g along Ubar [m/s2].

Usage
    In system/controlDict, with libs ("libcohesiveHardSphere.so"):
    \verbatim
    functions
    {
        meanVelocity
        {
            type    meanVelocityGravity;
            libs    ("libcohesiveHardSphere.so");
            U       U.air;          // default U
            Ubar    (5 0 0);
        }
    }
    \endverbatim

SourceFiles
    meanVelocityGravity.C

See also
    Foam::fv::meanVelocityForce
    doc/function-objects.md

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_meanVelocityGravity_H
#define functionObjects_meanVelocityGravity_H

#include "fvMeshFunctionObject.H"
#include "writeFile.H"
#include "uniformDimensionedFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                     Class meanVelocityGravity Declaration
\*---------------------------------------------------------------------------*/

class meanVelocityGravity
:
    public fvMeshFunctionObject,
    public writeFile
{
    // Private data

        //- Name of the velocity field
        word UName_;

        //- Mean velocity to hold
        vector Ubar_;

        //- Unit vector along Ubar
        vector flowDir_;


    // Private Member Functions

        //- The solver's g, registered on Time
        uniformDimensionedVectorField& g() const;

        //- Set the mean of U back to Ubar and, with drive, add the
        //  difference over the step to g; <U> before the correction
        scalar correct(const bool drive);

        //- No copy construct
        meanVelocityGravity(const meanVelocityGravity&) = delete;

        //- No copy assignment
        void operator=(const meanVelocityGravity&) = delete;


public:

    //- Runtime type information
    TypeName("meanVelocityGravity");


    // Constructors

        //- Construct from Time and dictionary
        meanVelocityGravity
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~meanVelocityGravity() = default;


    // Member Functions

        //- Read Ubar and the velocity's name
        virtual bool read(const dictionary& dict);

        //- Correct U and g after the step
        virtual bool execute();

        //- Nothing: execute writes every step
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
