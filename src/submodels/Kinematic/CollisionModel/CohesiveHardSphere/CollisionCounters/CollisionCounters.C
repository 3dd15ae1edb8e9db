/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CollisionCounters.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
void Foam::CollisionCounters<CloudType>::writeHeader()
{
    const polyBoundaryMesh& patches = cloud_.mesh().boundaryMesh();
    OFstream& os = file_.file();
    file_.writeHeader(os, "cohesiveHardSphere collisions, cumulative");
    file_.writeCommented(os, "Time");
    for
    (
        const char* column
      : {"collisions", "bounces", "agglomerations", "repeats",
         "wallCollisions", "parcels", "wallCaptures"}
    )
    {
        os  << tab << column;
    }
    for (const label patchi : walls_.depositingPatches())
    {
        const word& name = patches[patchi].name();
        os  << tab << name << "Depositions" << tab
            << name << "DepositedMass";
    }
    for (const label patchi : walls_.wallPatches())
    {
        os  << tab << patches[patchi].name() << "WallCollisions";
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::CollisionCounters<CloudType>::CollisionCounters
(
    const subModelBase& model,
    const CloudType& cloud,
    const WallLaws<CloudType>& walls,
    const label maxCollisions
)
:
    cloud_(cloud),
    walls_(walls),
    maxCollisions_(maxCollisions),
    collisions_(0),
    bounces_(0),
    agglomerations_(0),
    repeats_(0),
    wallCollisions_(0),
    wallCaptures_(0),
    patchWallCollisions_(),
    file_
    (
        cloud.mesh(),
        fileName(cloud.name())/model.modelType(),
        "collisions",
        model.coeffDict()
    )
{
    model.getModelProperty("collisions", collisions_);
    model.getModelProperty("bounces", bounces_);
    model.getModelProperty("agglomerations", agglomerations_);
    model.getModelProperty("repeats", repeats_);
    model.getModelProperty("wallCollisions", wallCollisions_);
    model.getModelProperty("wallCaptures", wallCaptures_);
    model.getModelProperty("patchWallCollisions", patchWallCollisions_);
    patchWallCollisions_.resize
    (
        cloud.mesh().boundaryMesh().size(),
        label(0)
    );

    if (Pstream::master())
    {
        writeHeader();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::CollisionCounters<CloudType>::add
(
    const stepCollisions::counts& step,
    const Deposits<CloudType>& deposits
)
{
    collisions_ += step.collisions;
    bounces_ += step.bounces;
    agglomerations_ += step.agglomerations;
    repeats_ += step.repeats;
    wallCollisions_ += step.wallCollisions;
    wallCaptures_ += step.wallCaptures;
    forAllConstIters(step.patchWallCollisions, iter)
    {
        patchWallCollisions_[iter.key()] += iter.val();
    }

    const label nParcels = returnReduce(cloud_.size(), sumOp<label>());

    Info<< "    cohesiveHardSphere: " << step.collisions << " collisions ("
        << step.bounces << " bounces, " << step.agglomerations
        << " agglomerations, " << step.repeats << " repeats), "
        << step.wallCollisions << " wall collisions (" << step.wallCaptures
        << " captured, " << step.wallRepeats << " repeats); cumulative "
        << collisions_ << " collisions, " << agglomerations_
        << " agglomerations, " << wallCollisions_ << " wall collisions, "
        << wallCaptures_ << " wall captures" << endl;

    const labelList depositing(walls_.depositingPatches());
    if (depositing.size() || step.depositCollisions)
    {
        Info<< "    cohesiveHardSphere: " << step.depositions
            << " depositions (" << step.depositedMass << " kg), "
            << step.depositCollisions << " collisions with deposits; "
            << deposits.spheres().size() << " deposits" << endl;
    }

    if (step.overlapping)
    {
        Info<< "    cohesiveHardSphere: " << step.overlapping
            << " pairs collided while overlapping" << endl;
    }
    if (step.capped)
    {
        WarningInFunction
            << step.capped << " contacts not collided in this step: a"
            << " particle reached " << maxCollisions_
            << " collisions in one step (inelastic collapse?)" << endl;
    }

    if (Pstream::master())
    {
        OFstream& os = file_.file();
        os  << cloud_.db().time().timeName() << tab
            << collisions_ << tab << bounces_ << tab << agglomerations_ << tab
            << repeats_ << tab << wallCollisions_ << tab << nParcels << tab
            << wallCaptures_;
        for (const label patchi : depositing)
        {
            os  << tab << deposits.patchDepositions()[patchi] << tab
                << deposits.patchDepositedMass()[patchi];
        }
        for (const label patchi : walls_.wallPatches())
        {
            os  << tab << patchWallCollisions_[patchi];
        }
        os  << endl;
    }
}


template<class CloudType>
void Foam::CollisionCounters<CloudType>::writeProperties
(
    subModelBase& model
) const
{
    model.setModelProperty("collisions", collisions_);
    model.setModelProperty("bounces", bounces_);
    model.setModelProperty("agglomerations", agglomerations_);
    model.setModelProperty("repeats", repeats_);
    model.setModelProperty("wallCollisions", wallCollisions_);
    model.setModelProperty("wallCaptures", wallCaptures_);
    model.setModelProperty("patchWallCollisions", patchWallCollisions_);
}


// ************************************************************************* //
