/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    The scheduler's spheres between processors: 11 scalars a sphere (m, r,
    x, U, omega) in one scalarList, so that a stream or a scatter carries a
    block of spheres as one list.

Usage
    \verbatim
    writeSpheres(os, spheres);      // on the sending processor
    readSpheres(is, spheres);       // appends, on the receiving one

    scalarList data(packSpheres(spheres));
    Pstream::scatter(data);
    unpackSpheres(data, spheres);   // appends
    \endverbatim

SourceFiles
    sphereStreams.C

See also
    Foam::stepCollisions

\*---------------------------------------------------------------------------*/

#ifndef sphereStreams_H
#define sphereStreams_H

#include "stepCollisions.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The spheres as one list of scalars
scalarList packSpheres(const UList<stepCollisions::sphere>& spheres);

//- The spheres of such a list, appended
void unpackSpheres
(
    const UList<scalar>& data,
    DynamicList<stepCollisions::sphere>& spheres
);

//- Write the spheres to the stream
void writeSpheres(Ostream& os, const UList<stepCollisions::sphere>& spheres);

//- Read spheres from the stream, appending them
void readSpheres(Istream& is, DynamicList<stepCollisions::sphere>& spheres);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
