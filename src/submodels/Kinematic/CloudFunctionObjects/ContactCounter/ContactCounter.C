/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

\*---------------------------------------------------------------------------*/

#include "ContactCounter.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ContactCounter<CloudType>::ContactCounter
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    contacts_(),
    onsets_(0),
    ends_(0),
    file_
    (
        owner.mesh(),
        fileName(owner.name())/typeName,
        "contacts",
        this->coeffDict()
    )
{
    if (Pstream::master())
    {
        OFstream& os = file_.file();
        file_.writeHeader(os, "contactCounter contacts, cumulative");
        file_.writeCommented(os, "Time");
        os  << tab << "onsets" << tab << "ends" << tab << "open" << endl;
    }
}


template<class CloudType>
Foam::ContactCounter<CloudType>::ContactCounter
(
    const ContactCounter<CloudType>& cc
)
:
    CloudFunctionObject<CloudType>(cc),
    contacts_(cc.contacts_),
    onsets_(cc.onsets_),
    ends_(cc.ends_),
    file_(cc.file_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::ContactCounter<CloudType>::open() const
{
    label n = 0;
    forAllConstIters(contacts_, iter)
    {
        for (const labelPair& other : iter.val())
        {
            if (iter.key() < other)
            {
                ++n;
            }
        }
    }
    return n;
}


template<class CloudType>
void Foam::ContactCounter<CloudType>::postMove
(
    typename CloudType::parcelType& p,
    const scalar,
    const point&,
    bool&
)
{
    const auto& records = p.collisionRecords().pairRecords();
    const labelPair self(p.origProc(), p.origId());
    auto iter = contacts_.find(self);

    // The common case, a parcel touching nothing now or before, costs one
    // look-up
    if (records.empty() && !iter.found())
    {
        return;
    }

    List<labelPair> now(records.size());
    forAll(records, i)
    {
        now[i] = labelPair(records[i].origProcOfOther(), records[i].origIdOfOther());
    }

    const List<labelPair> before(iter.found() ? *iter : List<labelPair>());

    for (const labelPair& other : now)
    {
        if (self < other && !before.found(other))
        {
            ++onsets_;
        }
    }
    for (const labelPair& other : before)
    {
        if (self < other && !now.found(other))
        {
            ++ends_;
        }
    }

    if (now.empty())
    {
        contacts_.erase(iter);
    }
    else
    {
        contacts_.set(self, now);
    }
}


template<class CloudType>
void Foam::ContactCounter<CloudType>::postEvolve()
{
    const label nOpen = open();

    Info<< "    contacts: " << onsets_ << " onsets, " << ends_ << " ends, "
        << nOpen << " open" << endl;

    if (Pstream::master())
    {
        OFstream& os = file_.file();
        os  << this->owner().db().time().timeName() << tab
            << onsets_ << tab << ends_ << tab << nOpen << endl;
    }

    // Not the base class's postEvolve: it calls write() at write times,
    // which aborts unless overridden, and the file is written every step
}


// ************************************************************************* //
