/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "Deposits.H"
#include "sphereStreams.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::Deposits<CloudType>::Deposits
(
    const subModelBase& model,
    const CloudType& cloud
)
:
    cloud_(cloud),
    deposits_(),
    patch_(),
    new_(),
    newPatch_(),
    newTime_(),
    patchDepositions_(),
    patchDepositedMass_(),
    file_()
{
    List<vector> x;
    scalarList d;
    scalarList m;
    wordList patchNames;
    model.getModelProperty("depositPositions", x);
    model.getModelProperty("depositDiameters", d);
    model.getModelProperty("depositMasses", m);
    model.getModelProperty("depositPatches", patchNames);
    model.getModelProperty("patchDepositions", patchDepositions_);
    model.getModelProperty("patchDepositedMass", patchDepositedMass_);

    const polyBoundaryMesh& patches = cloud_.mesh().boundaryMesh();
    forAll(x, k)
    {
        deposits_.append
        (
            stepCollisions::sphere{m[k], 0.5*d[k], x[k], Zero, Zero}
        );
        patch_.append(patches.findPatchID(patchNames[k]));
    }
    patchDepositions_.resize(patches.size(), label(0));
    patchDepositedMass_.resize(patches.size(), scalar(0));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::Deposits<CloudType>::listIn(const fileName& dir)
{
    file_.reset(new OFstream(dir/"deposits.dat"));
    file_()
        << "# Deposits of cloud " << cloud_.name()
        << " as they were fixed" << nl
        << "# time\tpatch\tx\ty\tz\td" << nl;
}


template<class CloudType>
void Foam::Deposits<CloudType>::take(const stepCollisions& step)
{
    new_.clear();
    newPatch_.clear();
    newTime_.clear();
    for (label d = step.nGivenDeposits(); d < step.deposits().size(); ++d)
    {
        new_.append(step.deposits()[d]);
        newPatch_.append(step.depositPatches()[d]);
        newTime_.append(step.depositTime(d));
    }
}


template<class CloudType>
void Foam::Deposits<CloudType>::add(const scalar dt)
{
    if (Pstream::parRun())
    {
        scalarList data(packSpheres(new_));
        labelList patches(newPatch_);
        scalarList times(newTime_);
        Pstream::scatter(data);
        Pstream::scatter(patches);
        Pstream::scatter(times);
        new_.clear();
        unpackSpheres(data, new_);
        newPatch_ = patches;
        newTime_ = times;
    }

    const polyBoundaryMesh& patches = cloud_.mesh().boundaryMesh();
    const scalar t0 = cloud_.db().time().value() - dt;
    forAll(new_, d)
    {
        const stepCollisions::sphere& s = new_[d];
        const label patchi = newPatch_[d];
        deposits_.append(s);
        patch_.append(patchi);
        ++patchDepositions_[patchi];
        patchDepositedMass_[patchi] += s.m;
        if (file_.valid())
        {
            file_()
                << t0 + newTime_[d] << tab << patches[patchi].name()
                << tab << s.x.x() << tab << s.x.y() << tab << s.x.z() << tab
                << 2*s.r << nl;
        }
    }
    if (file_.valid() && new_.size())
    {
        file_().flush();
    }
}


template<class CloudType>
void Foam::Deposits<CloudType>::writeProperties(subModelBase& model) const
{
    List<vector> x(deposits_.size());
    scalarList d(deposits_.size());
    scalarList m(deposits_.size());
    wordList patchNames(deposits_.size());
    const polyBoundaryMesh& patches = cloud_.mesh().boundaryMesh();
    forAll(deposits_, k)
    {
        x[k] = deposits_[k].x;
        d[k] = 2*deposits_[k].r;
        m[k] = deposits_[k].m;
        patchNames[k] = patches[patch_[k]].name();
    }
    model.setModelProperty("depositPositions", x);
    model.setModelProperty("depositDiameters", d);
    model.setModelProperty("depositMasses", m);
    model.setModelProperty("depositPatches", patchNames);
    model.setModelProperty("patchDepositions", patchDepositions_);
    model.setModelProperty("patchDepositedMass", patchDepositedMass_);
}


// ************************************************************************* //
