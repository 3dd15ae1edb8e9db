/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "TrackingBooks.H"
#include "coeffReaders.H"
#include "HashTable.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::TrackingBooks<CloudType>::injectedTotal() const
{
    // Each injection model's count is over all processors already
    label total = 0;
    for (const auto& injector : cloud_.injectors())
    {
        total += injector.parcelsAddedTotal();
    }
    return total;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::TrackingBooks<CloudType>::TrackingBooks
(
    const CloudType& cloud,
    wallInteraction* handOff,
    const dictionary& coeffs
)
:
    cloud_(cloud),
    handOff_(handOff),
    active_(coeffReaders::getSwitchOrDefault(coeffs, "trackingBooks", true)),
    recorded_(false),
    parcels_(0),
    injected_(0),
    keys_()
{
    if (active_ && !handOff_)
    {
        Info<< "collisionModel cohesiveHardSphere: the tracking's books are"
            << " not kept: they need patchInteractionModel cohesiveHardSphere"
            << " (its count of escapes)" << endl;
        active_ = false;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::TrackingBooks<CloudType>::check
(
    const label parcels,
    const UList<labelPair>& keysNow
)
{
    if (!active_)
    {
        return;
    }
    const label escaped =
        returnReduce(handOff_->escaped().size(), sumOp<label>());
    const label injected = injectedTotal() - injected_;
    const label expected = parcels_ - escaped + injected;
    if (!recorded_ || parcels == expected)
    {
        handOff_->clearEscaped();
        return;
    }

    // Which particles: those of the last step's end, less those escaped,
    // not among those now
    const label nProcs = Pstream::nProcs();
    const label proci = Pstream::myProcNo();
    List<List<labelPair>> before(nProcs), gone(nProcs), now(nProcs);
    before[proci] = keys_;
    gone[proci] = handOff_->escaped();
    now[proci] = keysNow;
    for (List<List<labelPair>>* keys : {&before, &gone, &now})
    {
        Pstream::gatherList(*keys);
    }

    const Time& time = cloud_.db().time();
    OStringStream msg;
    msg << "collisionModel cohesiveHardSphere of cloud " << cloud_.name()
        << ": the books of the cloud's tracking before step "
        << time.timeIndex() << " (time " << time.timeName()
        << ") do not hold: " << parcels_ << " parcels after the last"
        << " step's collisions, " << escaped << " escaped through patches"
        << " since, " << injected << " injected, " << parcels
        << " parcels now (expected " << expected << ").";
    if (Pstream::master())
    {
        typedef HashTable<label, labelPair, labelPair::Hash<>> keyProc;
        keyProc left;
        forAll(now, i)
        {
            for (const labelPair& k : now[i])
            {
                left.set(k, i);
            }
            for (const labelPair& k : gone[i])
            {
                left.set(k, -1);
            }
        }
        msg << nl << "Particles (origProc origId) missing, with the processor"
            << " that held them:";
        forAll(before, i)
        {
            for (const labelPair& k : before[i])
            {
                if (!left.found(k))
                {
                    msg << ' ' << k << " on " << i;
                }
            }
        }
    }
    msg << nl << "They left the cloud in its tracking other than through a"
        << " patch: lost by the tracking, or removed by a cloud function"
        << " object (particleCollector with removeCollected yes). If a"
        << " function object removes them by design, set trackingBooks off"
        << " in cohesiveHardSphereCoeffs";

    string message(msg.str());
    Pstream::scatter(message);
    FatalErrorInFunction
        << message.c_str() << nl << exit(FatalError);
}


template<class CloudType>
void Foam::TrackingBooks<CloudType>::record()
{
    if (!active_)
    {
        return;
    }
    // What escaped in the events' own moves is in their books
    handOff_->clearEscaped();
    keys_.clear();
    for (const auto& p : cloud_)
    {
        keys_.append(labelPair(p.origProc(), p.origId()));
    }
    parcels_ = returnReduce(keys_.size(), sumOp<label>());
    injected_ = injectedTotal();
    recorded_ = true;
}


// ************************************************************************* //
