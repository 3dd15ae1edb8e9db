/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphereStreams.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::scalarList Foam::packSpheres
(
    const UList<stepCollisions::sphere>& spheres
)
{
    scalarList data(11*spheres.size());
    label k = 0;
    for (const stepCollisions::sphere& s : spheres)
    {
        data[k++] = s.m;
        data[k++] = s.r;
        for (const vector* v : {&s.x, &s.U, &s.omega})
        {
            for (direction d = 0; d < 3; ++d)
            {
                data[k++] = (*v)[d];
            }
        }
    }
    return data;
}


void Foam::unpackSpheres
(
    const UList<scalar>& data,
    DynamicList<stepCollisions::sphere>& spheres
)
{
    for (label k = 0; k < data.size(); k += 11)
    {
        spheres.append
        (
            stepCollisions::sphere
            {
                data[k],
                data[k + 1],
                vector(data[k + 2], data[k + 3], data[k + 4]),
                vector(data[k + 5], data[k + 6], data[k + 7]),
                vector(data[k + 8], data[k + 9], data[k + 10])
            }
        );
    }
}


void Foam::writeSpheres
(
    Ostream& os,
    const UList<stepCollisions::sphere>& spheres
)
{
    os  << packSpheres(spheres);
}


void Foam::readSpheres
(
    Istream& is,
    DynamicList<stepCollisions::sphere>& spheres
)
{
    unpackSpheres(scalarList(is), spheres);
}


// ************************************************************************* //
