/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later

Description
    The scheduler's spheres on a stream between processors: 11 scalars a
    sphere (m, r, x, U, omega) in one scalarList, so that a stream carries
    a block of spheres as one list.

Usage
    \verbatim
    writeSpheres(os, spheres);      // on the sending processor
    readSpheres(is, spheres);       // appends, on the receiving one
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

//- Write the spheres to the stream
void writeSpheres(Ostream& os, const UList<stepCollisions::sphere>& spheres);

//- Read spheres from the stream, appending them
void readSpheres(Istream& is, DynamicList<stepCollisions::sphere>& spheres);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
