/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "AgglomerateSizes.H"
#include "coeffReaders.H"
#include "OFstream.H"
#include "SortableList.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::Map<Foam::label> Foam::AgglomerateSizes<CloudType>::histogram() const
{
    Map<label> parcels;
    for (const auto& p : this->owner())
    {
        const scalar volumes = pow3(p.d()/primaryDiameter_);
        const label n = label(std::lround(volumes));
        if (!(n >= 1 && mag(volumes - n) <= 1e-6*volumes))
        {
            FatalErrorInFunction
                << "cloudFunction agglomerateSizes of cloud "
                << this->owner().name() << ": parcel ("
                << p.origProc() << ' ' << p.origId() << ") at "
                << p.position() << " of diameter " << p.d() << " m holds "
                << volumes << " primary volumes of primaryDiameter "
                << primaryDiameter_ << " m, not a whole number: the sizes"
                << " are counted for primaries of one diameter, each"
                << " agglomerate a sphere of their volume" << nl
                << exit(FatalError);
        }
        ++parcels(n);
    }
    Pstream::mapCombineGather(parcels, plusEqOp<label>());
    return parcels;
}


template<class CloudType>
void Foam::AgglomerateSizes<CloudType>::write()
{
    const Map<label> parcels(histogram());
    if (!Pstream::master())
    {
        return;
    }

    SortableList<label> sizes(parcels.toc());
    label nParcels = 0;
    label primaries = 0;
    for (const label n : sizes)
    {
        nParcels += parcels[n];
        primaries += n*parcels[n];
    }
    auto share = [&](const label n)
    {
        return primaries ? scalar(n*parcels.lookup(n, 0))/primaries : 0;
    };

    const Time& time = this->owner().db().time();
    const fileName dir
    (
        time.globalPath()/functionObject::outputPrefix/this->owner().name()
       /"agglomerates"/time.timeName()
    );
    mkDir(dir);
    OFstream os(dir/"sizes.dat");
    os  << "# agglomerateSizes of cloud " << this->owner().name() << " at "
        << time.timeName() << " s, primaryDiameter " << primaryDiameter_
        << " m" << nl << "# size\tparcels\tprimaries\tshare" << nl;
    for (const label n : sizes)
    {
        os  << n << tab << parcels[n] << tab << n*parcels[n] << tab
            << share(n) << nl;
    }

    const scalar large = 1 - share(1) - share(2) - share(3);
    OFstream& series = file_.file();
    series
        << time.timeName() << tab << nParcels << tab
        << nParcels - parcels.lookup(1, 0) << tab << primaries << tab
        << share(1) << tab << share(2) << tab << share(3) << tab
        << (primaries ? large : 0) << endl;

    Info<< "    agglomerates: " << nParcels - parcels.lookup(1, 0) << " of "
        << nParcels << " parcels; shares of the " << primaries
        << " primaries in sizes 1, 2, 3, 4+: " << share(1) << ' '
        << share(2) << ' ' << share(3) << ' ' << (primaries ? large : 0)
        << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::AgglomerateSizes<CloudType>::AgglomerateSizes
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    primaryDiameter_
    (
        coeffReaders::getScalar
        (
            this->coeffDict(),
            "primaryDiameter",
            coeffReaders::above(0)
        )
    ),
    file_
    (
        owner.mesh(),
        fileName(owner.name())/"agglomerates",
        "shares",
        this->coeffDict()
    )
{
    coeffReaders::checkKeys
    (
        this->coeffDict(),
        {"type", "primaryDiameter", "writePrecision", "writeToFile",
         "useUserTime"}
    );
    if (Pstream::master())
    {
        OFstream& os = file_.file();
        file_.writeHeader(os, "agglomerateSizes: shares of the primaries");
        file_.writeCommented(os, "Time");
        os  << tab << "parcels" << tab << "agglomerates" << tab
            << "primaries" << tab << "share1" << tab << "share2" << tab
            << "share3" << tab << "share4plus" << endl;
    }
}


template<class CloudType>
Foam::AgglomerateSizes<CloudType>::AgglomerateSizes
(
    const AgglomerateSizes<CloudType>& as
)
:
    CloudFunctionObject<CloudType>(as),
    primaryDiameter_(as.primaryDiameter_),
    file_(as.file_)
{}


// ************************************************************************* //
