/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "StepBooks.H"
#include "compensatedSum.H"
#include "HashTable.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::StepBooks<CloudType>::StepBooks(const CloudType& cloud)
:
    cloud_(cloud),
    parcels_(0),
    mass_(0),
    merged_(),
    injected_(),
    removedMass_(),
    injectedMass_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::StepBooks<CloudType>::begin
(
    const label parcels,
    const scalar mass
)
{
    parcels_ = parcels;
    mass_ = mass;
    merged_.clear();
    injected_.clear();
    removedMass_.clear();
    injectedMass_.clear();
}


template<class CloudType>
void Foam::StepBooks<CloudType>::check
(
    const label agglomerations,
    const label depositions,
    const scalar depositedMass,
    const UList<labelPair>& keysBefore
) const
{
    const label nBefore = parcels_;
    const scalar massBefore = mass_;
    const label nAfter = returnReduce(cloud_.size(), sumOp<label>());
    auto sum = [](const UList<scalar>& masses)
    {
        compensatedSum local;
        for (const scalar m : masses)
        {
            local.add(m);
        }
        return returnReduce(local.value(), sumOp<scalar>());
    };
    const scalar massAfter =
        (massBefore - sum(removedMass_)) + sum(injectedMass_);

    // In flight and deposited: the mass of the step's start
    if
    (
        nAfter == nBefore - agglomerations - depositions
     && mag(massAfter + depositedMass - massBefore) <= 1e-12*massBefore
    )
    {
        return;
    }

    // Which particles: those before, less those the step merged, and those
    // injected, against those after, over all processors
    const label nProcs = Pstream::nProcs();
    const label proci = Pstream::myProcNo();
    List<List<labelPair>> before(nProcs), injected(nProcs), after(nProcs);
    before[proci] = keysBefore;
    injected[proci] = injected_;
    for (const auto& p : cloud_)
    {
        after[proci].append(labelPair(p.origProc(), p.origId()));
    }
    for (List<List<labelPair>>* keys : {&before, &injected, &after})
    {
        Pstream::gatherList(*keys);
    }

    const Time& time = cloud_.db().time();
    OStringStream msg;
    msg << "collisionModel cohesiveHardSphere of cloud " << cloud_.name()
        << ": the books of step " << time.timeIndex() << " (time "
        << time.timeName() << ") do not hold: " << nBefore
        << " parcels before, " << agglomerations << " agglomerations, "
        << depositions << " depositions, " << nAfter
        << " parcels after (expected "
        << nBefore - agglomerations - depositions << "); mass " << massBefore
        << " kg before, " << massAfter << " kg after and " << depositedMass
        << " kg deposited.";
    if (Pstream::master())
    {
        typedef HashTable<label, labelPair, labelPair::Hash<>> keyCount;
        keyCount expected;
        keyCount found;
        keyCount from;
        forAll(before, i)
        {
            for (const labelPair& k : before[i])
            {
                ++expected(k);
                from.set(k, i);
            }
            for (const labelPair& k : injected[i])
            {
                ++expected(k);
                from.set(k, i);
            }
            for (const labelPair& k : after[i])
            {
                ++found(k);
            }
        }
        for (const labelPair& k : merged_)
        {
            --expected(k);
        }

        msg << nl << "Parcels per processor, before -> after:";
        forAll(before, i)
        {
            msg << ' ' << before[i].size() << " -> " << after[i].size();
        }
        msg << nl << "Particles (origProc origId) missing, with the processor"
            << " that held them:";
        forAllConstIters(expected, iter)
        {
            if (found.lookup(iter.key(), 0) < iter.val())
            {
                msg << ' ' << iter.key() << " on " << from[iter.key()];
            }
        }
        msg << nl << "Particles present more often than the step leaves"
            << " them (merged, or duplicated), on processors:";
        forAllConstIters(found, iter)
        {
            if (iter.val() > expected.lookup(iter.key(), 0))
            {
                msg << ' ' << iter.key() << " on";
                forAll(after, i)
                {
                    if (after[i].found(iter.key()))
                    {
                        msg << ' ' << i;
                    }
                }
            }
        }
    }

    // Every processor stops with the master's account
    string message(msg.str());
    Pstream::scatter(message);
    FatalErrorInFunction
        << message.c_str() << nl << exit(FatalError);
}


// ************************************************************************* //
