/*---------------------------------------------------------------------------*\
    cohesiveHardSphere: a cohesive hard-sphere collision model with
    agglomeration for OpenFOAM's Lagrangian kinematic clouds.
-------------------------------------------------------------------------------
License
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "coeffReaders.H"
#include "Switch.H"
#include "OStringStream.H"

#include <cmath>

// * * * * * * * * * * * * * * * * Functions  * * * * * * * * * * * * * * * //

bool Foam::coeffReaders::range::contains(const scalar x) const
{
    // NaN fails every comparison, so it is never inside
    const bool aboveLower = lowerIncluded ? x >= lower : x > lower;
    const bool belowUpper = upperIncluded ? x <= upper : x < upper;
    return (aboveLower && belowUpper) || (zeroIncluded && x == 0);
}


Foam::string Foam::coeffReaders::range::str() const
{
    // Round bounds, printed alike whatever the case's writePrecision
    OStringStream os;
    os.precision(6);
    if (zeroIncluded)
    {
        os  << "0 or ";
    }
    os  << (lowerIncluded ? "[" : "(") << lower << ", ";
    if (upper >= GREAT)
    {
        os  << "inf)";
    }
    else
    {
        os  << upper << (upperIncluded ? "]" : ")");
    }
    return os.str();
}


Foam::coeffReaders::range
Foam::coeffReaders::closed(const scalar lo, const scalar hi)
{
    return range{lo, true, hi, true, false};
}


Foam::coeffReaders::range Foam::coeffReaders::atLeast(const scalar lo)
{
    return range{lo, true, VGREAT, false, false};
}


Foam::coeffReaders::range Foam::coeffReaders::above(const scalar lo)
{
    return range{lo, false, VGREAT, false, false};
}


Foam::coeffReaders::range
Foam::coeffReaders::open(const scalar lo, const scalar hi)
{
    return range{lo, false, hi, false, false};
}


Foam::coeffReaders::range
Foam::coeffReaders::zeroOr(const scalar lo, const scalar hi)
{
    return range{lo, true, hi, true, true};
}


namespace Foam
{
namespace coeffReaders
{

//- Stop on the value of key, saying what is wrong with it
static void badValue
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const std::string& why
)
{
    FatalIOErrorInFunction(dict)
        << "Bad value of keyword '" << key << "' in dictionary "
        << dict.name() << ": " << key << " = " << value << " "
        << why.c_str() << nl
        << exit(FatalIOError);
}


static void checkInRange
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const range& r
)
{
    if (!r.contains(value))
    {
        badValue(dict, key, value, "is outside the allowed range " + r.str());
    }
}

} // End namespace coeffReaders
} // End namespace Foam


void Foam::coeffReaders::checkPrimitive
(
    const dictionary& dict,
    const word& key
)
{
    const entry* e = dict.findEntry(key, keyType::LITERAL);
    if (e && e->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Bad value of keyword '" << key << "' in dictionary "
            << dict.name() << ": " << key << " is a dictionary where a"
            << " single value belongs" << nl << exit(FatalIOError);
    }
}


Foam::scalar Foam::coeffReaders::getScalar
(
    const dictionary& dict,
    const word& key,
    const range& r
)
{
    checkPrimitive(dict, key);
    const scalar value = dict.get<scalar>(key, keyType::LITERAL);
    checkInRange(dict, key, value, r);
    return value;
}


Foam::scalar Foam::coeffReaders::getScalarOrDefault
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const range& r
)
{
    checkPrimitive(dict, key);
    const scalar value = dict.getOrDefault<scalar>(key, deflt, keyType::LITERAL);
    checkInRange(dict, key, value, r);
    return value;
}


Foam::label Foam::coeffReaders::getCountOrDefault
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const range& r
)
{
    const scalar value = getScalarOrDefault(dict, key, deflt, r);
    if (value != std::round(value))
    {
        badValue(dict, key, value, "is not a whole number");
    }
    return label(value);
}


void Foam::coeffReaders::checkKeys
(
    const dictionary& dict,
    const wordList& allowed
)
{
    for (const entry& e : dict)
    {
        if (!allowed.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown keyword '" << e.keyword() << "' in dictionary "
                << dict.name() << ": allowed are " << allowed << nl
                << exit(FatalIOError);
        }
    }
}


bool Foam::coeffReaders::getSwitch(const dictionary& dict, const word& key)
{
    checkPrimitive(dict, key);
    const word str(dict.get<word>(key, keyType::LITERAL));
    const Switch sw(str, true);

    if (!sw.valid())
    {
        FatalIOErrorInFunction(dict)
            << "Bad value of keyword '" << key << "' in dictionary "
            << dict.name() << ": " << key << " = " << str
            << " is not one of on/off, yes/no, true/false" << nl
            << exit(FatalIOError);
    }
    return bool(sw);
}


bool Foam::coeffReaders::getSwitchOrDefault
(
    const dictionary& dict,
    const word& key,
    const bool def
)
{
    return dict.found(key, keyType::LITERAL) ? getSwitch(dict, key) : def;
}


// ************************************************************************* //
