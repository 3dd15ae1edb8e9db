/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "meanVelocityGravity.H"
#include "volFields.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(meanVelocityGravity, 0);
    addToRunTimeSelectionTable(functionObject, meanVelocityGravity, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::uniformDimensionedVectorField&
Foam::functionObjects::meanVelocityGravity::g() const
{
    if (!time_.foundObject<uniformDimensionedVectorField>("g"))
    {
        FatalErrorInFunction
            << type() << " " << name() << ": the solver has no g, through"
            << " which this function object drives the flow"
            << exit(FatalError);
    }
    return time_.lookupObjectRef<uniformDimensionedVectorField>("g");
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::meanVelocityGravity::meanVelocityGravity
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    writeFile(mesh_, name, "meanVelocity", dict),
    UName_("U"),
    Ubar_(Zero),
    flowDir_(Zero)
{
    read(dict);

    // A restart continues with the g of the run it continues, saved after
    // that run's correction of the written step, whose U was written before
    // it: the restart corrects the U it reads, g as it is (a g given without
    // 'corrected', as the channel tutorial seeds it, comes with a U that
    // needs none)
    vector g0;
    if (getProperty("g", g0))
    {
        g().value() = g0;
    }
    Info<< type() << " " << name << ": g = " << g().value()
        << " at the start" << endl;
    bool corrected = false;
    if (getProperty("corrected", corrected) && corrected)
    {
        const scalar Umean = correct(false);
        Info<< type() << " " << name << ": restarted: the written step's"
            << " correction of U, uncorrected Umean = " << Umean << endl;
    }

    if (Pstream::master())
    {
        OFstream& os = file();
        writeHeader(os, "meanVelocityGravity: mean velocity along Ubar before"
            " the step's correction, and g along Ubar [m/s2]");
        writeCommented(os, "Time");
        os  << tab << "Umean" << tab << "g" << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::meanVelocityGravity::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    writeFile::read(dict);

    UName_ = dict.getOrDefault<word>("U", "U");
    Ubar_ = dict.get<vector>("Ubar");
    if (mag(Ubar_) <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Ubar = " << Ubar_ << ": the mean velocity must not be zero"
            << exit(FatalIOError);
    }
    flowDir_ = Ubar_/mag(Ubar_);

    return true;
}


Foam::scalar Foam::functionObjects::meanVelocityGravity::correct
(
    const bool drive
)
{
    volVectorField& U = lookupObjectRef<volVectorField>(UName_);
    const scalarField& V = mesh_.V();

    const scalar Umean =
        gSum((flowDir_ & U.primitiveField())*V)/gSum(V);
    const scalar dU = mag(Ubar_) - Umean;

    U.primitiveFieldRef() += flowDir_*dU;
    U.correctBoundaryConditions();

    // meanVelocityForce's correction with rAU taken as deltaT, where
    // meanVelocityForce has the solver's 1/A, which no function object
    // sees; a larger A makes g reach the force the flow needs over a few
    // steps rather than in one
    if (drive)
    {
        uniformDimensionedVectorField& g = this->g();
        g.value() += flowDir_*dU/time_.deltaTValue();
        setProperty("g", g.value());
        setProperty("corrected", true);
    }
    return Umean;
}


bool Foam::functionObjects::meanVelocityGravity::execute()
{
    const scalar Umean = correct(true);
    const uniformDimensionedVectorField& g = this->g();

    Log << type() << " " << name() << ": uncorrected Umean = " << Umean
        << ", g = " << (flowDir_ & g.value()) << endl;

    if (Pstream::master())
    {
        file()
            << time_.timeName() << tab << Umean << tab
            << (flowDir_ & g.value()) << endl;
    }

    return true;
}


bool Foam::functionObjects::meanVelocityGravity::write()
{
    return true;
}


// ************************************************************************* //
