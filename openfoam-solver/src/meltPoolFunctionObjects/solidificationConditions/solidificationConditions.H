/*---------------------------------------------------------------------------*\
    meltPoolFunctionObjects: measurements of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::functionObjects::solidificationConditions

Description
    Temperature gradient G, solidification rate R and cooling rate where
    the metal solidifies, the quantities of solidification maps: a cell
    solidifies in the step in which its liquid fraction falls through one
    half (metal fraction above one half). There
        G = |grad T|,  cooling rate = -dT/dt,  R = cooling rate / G,
    R being the speed of the isotherms through the cell (dT/dt = -G R for a
    front moving along the gradient).

    Writes postProcessing/<name>/<startTime>/solidification.csv (every
    event: time, track, position, G, R, cooling rate) and tracks.csv (per
    track of the scan path: number of events, mean, minimum and maximum of
    G, R and cooling rate), the latter at each write. The statistics are
    kept with each written time (uniform/functionObjects), so a run
    restarted from it carries on with them.

        solidificationConditions
        {
            type    solidificationConditions;
            libs    ("libmeltPoolFunctionObjects.so");
        }

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_solidificationConditions_H
#define functionObjects_solidificationConditions_H

#include "scanTrackFunctionObject.H"
#include "volFields.H"

namespace Foam
{
namespace functionObjects
{

class solidificationConditions
:
    public scanTrackFunctionObject
{
    // Running statistics of one quantity over one track.
    struct statistics
    {
        label count = 0;
        scalar sum = 0;
        scalar min = GREAT;
        scalar max = -GREAT;
        void add(const scalar v) { ++count; sum += v; min = Foam::min(min, v); max = Foam::max(max, v); }
        scalar mean() const { return count ? sum/count : 0; }
    };

    List<FixedList<statistics, 3>> tracks_;     // G, R, cooling rate
    autoPtr<OFstream> events_;

public:

    TypeName("solidificationConditions");

    solidificationConditions(const word& name, const Time& runTime, const dictionary& dict);

    bool execute() override;
    bool write() override;
};

} // End namespace functionObjects
} // End namespace Foam

#endif
