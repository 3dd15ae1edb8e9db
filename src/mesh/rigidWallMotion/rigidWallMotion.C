/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "rigidWallMotion.H"
#include "periodicTranslations.H"
#include "fixedValueFvPatchFields.H"
#include "SVD.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rigidWallMotion::checkImages(const label patchi) const
{
    const vector& Omega = spin_[patchi];
    for (const vector& t : translations_)
    {
        if (mag(Omega ^ t) > 1e-9*mag(Omega)*mag(t))
        {
            FatalErrorInFunction
                << "The wall of patch " << mesh_.boundaryMesh()[patchi].name()
                << " spins at " << Omega << " rad/s, and the mesh's cyclic"
                << " patches translate by " << t << " m, not along its axis:"
                << " its periodic images would not move as it does. The wall"
                << " law of collisionModel cohesiveHardSphere takes a"
                << " spinning wall whose cyclic patches lie along its axis"
                << nl << exit(FatalError);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidWallMotion::rigidWallMotion
(
    const polyMesh& mesh,
    const boolList& tracked
)
:
    mesh_(mesh),
    tracked_(tracked),
    centre_(tracked.size(), Zero),
    length_(tracked.size(), Zero),
    inverse_(tracked.size()),
    translations_(periodicTranslations(mesh).translations()),
    normals_(tracked.size()),
    along_(tracked.size()),
    velocity_(tracked.size(), Zero),
    spin_(tracked.size(), Zero)
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const label nPatches = tracked_.size();

    // The centres: each patch's count and sum of face centres
    scalarList sums(4*nPatches, Zero);
    forAll(tracked_, patchi)
    {
        if (!tracked_[patchi])
        {
            continue;
        }
        for (const point& x : patches[patchi].faceCentres())
        {
            sums[4*patchi] += 1;
            for (direction d = 0; d < 3; ++d)
            {
                sums[4*patchi + 1 + d] += x[d];
            }
        }
    }
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    forAll(tracked_, patchi)
    {
        const scalar n = sums[4*patchi];
        if (n > 0)
        {
            centre_[patchi] =
                vector(sums[4*patchi + 1], sums[4*patchi + 2], sums[4*patchi + 3])
               /n;
        }
    }

    // The normal matrix sum J^T P J of the velocities along the faces, P
    // the projection onto a face's plane, J x = V + Omega x r for
    // x = (V, Omega); and the sum of |r|^2, r = x_f - c
    const label m = 37;
    scalarList normal(m*nPatches, Zero);
    forAll(tracked_, patchi)
    {
        if (!tracked_[patchi])
        {
            continue;
        }
        // The mesh is static: its normals once
        normals_[patchi] = patches[patchi].faceNormals();
        const vectorField& nf = normals_[patchi];
        const vectorField& Cf = patches[patchi].faceCentres();
        scalar* A = &normal[m*patchi];
        forAll(Cf, facei)
        {
            const vector r(Cf[facei] - centre_[patchi]);
            const tensor P(I - sqr(nf[facei]));
            // Columns of J: e_k for V, e_k x r for Omega
            vector J[6];
            for (direction k = 0; k < 3; ++k)
            {
                vector e(Zero);
                e[k] = 1;
                J[k] = e;
                J[3 + k] = e ^ r;
            }
            for (label i = 0; i < 6; ++i)
            {
                const vector PJ(P & J[i]);
                for (label j = 0; j < 6; ++j)
                {
                    A[6*i + j] += J[j] & PJ;
                }
            }
            A[36] += magSqr(r);
        }
    }
    Pstream::listCombineGather(normal, plusEqOp<scalar>());
    Pstream::listCombineScatter(normal);

    // For (V, L Omega), L the patch's rms radius: both parts of one size
    forAll(tracked_, patchi)
    {
        const scalar n = sums[4*patchi];
        if (!tracked_[patchi] || n == 0)
        {
            continue;
        }
        const scalar* A = &normal[m*patchi];
        length_[patchi] = max(sqrt(A[36]/n), VSMALL);
        scalarRectangularMatrix As(6, 6);
        for (label i = 0; i < 6; ++i)
        {
            for (label j = 0; j < 6; ++j)
            {
                As(i, j) =
                    A[6*i + j]
                   /((i < 3 ? 1 : length_[patchi])*(j < 3 ? 1 : length_[patchi]));
            }
        }
        // Motions the faces cannot show (singular values to round-off)
        // are none: the pseudo-inverse
        inverse_[patchi] = SVD(As, 1e-10).VSinvUt();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::rigidWallMotion::update(const volVectorField& U)
{
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    const label nPatches = tracked_.size();

    // A wall moves only where the flow's condition on it is a fixed value:
    // elsewhere its U is the fluid's. Each such patch's bounds of its
    // faces' velocities along them (min of Ut, of -Ut) and its largest
    // speed (min of -|U|), in one reduction
    boolList fixed(nPatches, false);
    scalarList bounds(7*nPatches, VGREAT);
    forAll(tracked_, patchi)
    {
        const fvPatchVectorField& Up = U.boundaryField()[patchi];
        fixed[patchi] =
            tracked_[patchi] && isA<fixedValueFvPatchVectorField>(Up);
        if (!fixed[patchi])
        {
            continue;
        }
        // The faces' velocities along them, for the fit too
        const vectorField& nf = normals_[patchi];
        vectorField& along = along_[patchi];
        along.setSize(Up.size());
        scalar* b = &bounds[7*patchi];
        forAll(Up, facei)
        {
            along[facei] = alongPlane(Up[facei], nf[facei]);
            const vector& Ut = along[facei];
            for (direction d = 0; d < 3; ++d)
            {
                b[d] = min(b[d], Ut[d]);
                b[3 + d] = min(b[3 + d], -Ut[d]);
            }
            b[6] = min(b[6], -mag(Up[facei]));
        }
    }
    Pstream::listCombineGather(bounds, minEqOp<scalar>());
    Pstream::listCombineScatter(bounds);

    // Faces at one velocity are a translation, exactly; the others are
    // fitted (the same patches on every processor)
    scalarList scale(nPatches, Zero);
    DynamicList<label> fitted;
    forAll(tracked_, patchi)
    {
        velocity_[patchi] = Zero;
        spin_[patchi] = Zero;
        const scalar* b = &bounds[7*patchi];
        // Not fixed, or without a face on any processor
        if (!fixed[patchi] || b[6] > 0)
        {
            continue;
        }
        scale[patchi] = -b[6];
        const vector lo(b[0], b[1], b[2]);
        const vector hi(-b[3], -b[4], -b[5]);
        if (mag(hi - lo) <= 1e-9*scale[patchi])
        {
            velocity_[patchi] = 0.5*(lo + hi);
            if (mag(velocity_[patchi]) <= 1e-9*scale[patchi])
            {
                velocity_[patchi] = Zero;
            }
        }
        else
        {
            fitted.append(patchi);
        }
    }
    if (fitted.empty())
    {
        return;
    }

    // The least-squares rigid motion: the normal equations' right side
    // sum J^T Ut = (sum Ut, sum (r/L) x Ut)
    scalarList rhs(6*nPatches, Zero);
    for (const label patchi : fitted)
    {
        const vectorField& Cf = patches[patchi].faceCentres();
        scalar* b = &rhs[6*patchi];
        forAll(Cf, facei)
        {
            const vector& Ut = along_[patchi][facei];
            const vector rUt
            (
                ((Cf[facei] - centre_[patchi])/length_[patchi]) ^ Ut
            );
            for (direction d = 0; d < 3; ++d)
            {
                b[d] += Ut[d];
                b[3 + d] += rUt[d];
            }
        }
    }
    Pstream::listCombineGather(rhs, plusEqOp<scalar>());
    Pstream::listCombineScatter(rhs);

    // Each face's departure from it, the largest over all processors
    scalarList departure(nPatches, Zero);
    for (const label patchi : fitted)
    {
        const scalarRectangularMatrix& inv = inverse_[patchi];
        scalar y[6];
        for (label i = 0; i < 6; ++i)
        {
            y[i] = 0;
            for (label j = 0; j < 6; ++j)
            {
                y[i] += inv(i, j)*rhs[6*patchi + j];
            }
        }
        velocity_[patchi] = vector(y[0], y[1], y[2]);
        spin_[patchi] = vector(y[3], y[4], y[5])/length_[patchi];

        const vectorField& nf = normals_[patchi];
        const vectorField& Cf = patches[patchi].faceCentres();
        forAll(Cf, facei)
        {
            const vector& Ut = along_[patchi][facei];
            const vector fit
            (
                along
                (
                    patchi,
                    velocity_[patchi],
                    spin_[patchi],
                    Cf[facei],
                    nf[facei]
                )
            );
            departure[patchi] = max(departure[patchi], mag(Ut - fit));
        }
    }
    Pstream::listCombineGather(departure, maxEqOp<scalar>());
    Pstream::listCombineScatter(departure);

    for (const label patchi : fitted)
    {
        if (departure[patchi] > 1e-6*scale[patchi])
        {
            FatalErrorInFunction
                << "The wall of patch " << patches[patchi].name()
                << " moves (" << U.name() << " on it) at velocities along"
                << " its faces that are not one rigid motion: they depart"
                << " by up to " << departure[patchi] << " m/s, of its"
                << " largest " << scale[patchi] << " m/s, from the nearest"
                << " (" << velocity_[patchi] << " m/s at " << centre_[patchi]
                << ", spinning at " << spin_[patchi] << " rad/s). The wall"
                << " law of collisionModel cohesiveHardSphere takes a wall"
                << " that moves as one body (a belt, a lid, a turntable, a"
                << " drum), not a flow profile" << nl << exit(FatalError);
        }
        if (mag(velocity_[patchi]) <= 1e-9*scale[patchi])
        {
            velocity_[patchi] = Zero;
        }
        if (mag(spin_[patchi])*length_[patchi] <= 1e-9*scale[patchi])
        {
            spin_[patchi] = Zero;
        }
        if (spin_[patchi] != vector::zero)
        {
            checkImages(patchi);
        }
    }
}


// ************************************************************************* //
