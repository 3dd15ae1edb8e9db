/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CohesiveHardSphereWallInteraction.H"
#include "wallPolyPatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::CohesiveHardSphereWallInteraction<CloudType>::
CohesiveHardSphereWallInteraction
(
    const dictionary& dict,
    CloudType& owner
)
:
    // No coefficients of its own: those of the collision model it serves,
    // cohesiveHardSphereCoeffs, stand for them (its output properties need
    // a named model)
    PatchInteractionModel<CloudType>(dict, owner, typeName)
{}


template<class CloudType>
Foam::CohesiveHardSphereWallInteraction<CloudType>::
CohesiveHardSphereWallInteraction
(
    const CohesiveHardSphereWallInteraction<CloudType>& pim
)
:
    PatchInteractionModel<CloudType>(pim),
    keys_(pim.keys_),
    fractions_(pim.fractions_),
    points_(pim.points_),
    normals_(pim.normals_),
    escaped_(pim.escaped_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
bool Foam::CohesiveHardSphereWallInteraction<CloudType>::correct
(
    typename CloudType::parcelType& p,
    const polyPatch& pp,
    bool& keepParticle
)
{
    if (!isA<wallPolyPatch>(pp))
    {
        // v1912 asks about constraint patches (cyclic, empty, symmetry,
        // wedge) too: the tracking's own
        if (polyPatch::constraintType(pp.type()))
        {
            return false;
        }
        escaped_.append(labelPair(p.origProc(), p.origId()));
        keepParticle = false;
        return true;
    }

    const polyMesh& mesh = this->owner().mesh();
    const label facei = p.face();
    const vector n(mesh.faceAreas()[facei]/mag(mesh.faceAreas()[facei]));

    keys_.append(labelPair(p.origProc(), p.origId()));
    fractions_.append(p.stepFraction());
    points_.append(mesh.faceCentres()[facei]);
    normals_.append(n);

    keepParticle = true;
    vector& U = p.U();
    const scalar Un = U & n;
    if (Un > 0)
    {
        U -= 2*Un*n;
    }
    return true;
}


template<class CloudType>
void Foam::CohesiveHardSphereWallInteraction<CloudType>::clearHits()
{
    keys_.clear();
    fractions_.clear();
    points_.clear();
    normals_.clear();
}


// ************************************************************************* //
