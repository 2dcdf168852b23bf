/*---------------------------------------------------------------------------*\
    meltPoolFunctionObjects: measurements of the PBF melt-pool solver.
    Licence: GPL-3.0-or-later (see LICENSE at the top of the repository).

Class
    Foam::functionObjects::scanTrackFunctionObject

Description
    What the measurements per scan track share: the laser's scan path (from
    constant/heatSourceProperties), the track each time step belongs to,
    and CSV files in postProcessing/<name>/<startTime>/, written by the
    master processor.

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_scanTrackFunctionObject_H
#define functionObjects_scanTrackFunctionObject_H

#include "fvMeshFunctionObject.H"
#include "OFstream.H"
#include "scanPath.H"
#include "cellNeighbours.H"

namespace Foam
{
namespace functionObjects
{

// postProcessing/<name>/<startTime> of a function object.
fileName outputDirectory(const Time& time, const word& name);

// A CSV file with its header line, on the master processor (empty elsewhere).
autoPtr<OFstream> openCsv(const fileName& file, const string& header);

// The time series <file> of function object <name> in a run restarted from
// a written time: openCsv's file, which begins with the rows up to the
// start time of the latest earlier run's file, so that the latest file
// holds the whole series once. The rows of that run after the start time
// (steps after its last write, redone now) and a torn last row are left
// out; so are the earlier rows, with a warning, when that file is missing
// or has other columns.
autoPtr<OFstream> openContinuedCsv
(
    const Time& time,
    const word& name,
    const word& file,
    const string& header
);


class scanTrackFunctionObject
:
    public fvMeshFunctionObject
{
protected:

    autoPtr<scanPath> path_;
    const fileName outputDir_;

    // The track of the step just taken: the one scanned at mid-step, or,
    // between tracks, the last one scanned (0 before the first). From the
    // scan path alone, so that a restarted run knows it too.
    label stepTrack() const;

    // The state entry (uniform/functionObjects) of a track, 0-based i.
    static word trackKey(const label i) { return "track" + Foam::name(i + 1); }

    // The beam's mid-step time.
    scalar beamTime() const { return time_.value() - 0.5*time_.deltaTValue(); }

public:

    scanTrackFunctionObject(const word& name, const Time& runTime, const dictionary& dict);
};

} // End namespace functionObjects
} // End namespace Foam

#endif
