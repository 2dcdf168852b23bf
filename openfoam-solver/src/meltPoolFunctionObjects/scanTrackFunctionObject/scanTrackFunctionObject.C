#include "scanTrackFunctionObject.H"
#include "IOdictionary.H"
#include "fvMesh.H"
#include "IFstream.H"

#include <algorithm>

Foam::fileName Foam::functionObjects::outputDirectory(const Time& time, const word& name)
{
    return time.globalPath()/"postProcessing"/name/time.timeName(time.startTime().value());
}


Foam::autoPtr<Foam::OFstream> Foam::functionObjects::openCsv
(
    const fileName& file,
    const string& header
)
{
    autoPtr<OFstream> os;
    if (Pstream::master())
    {
        mkDir(file.path());
        os.reset(new OFstream(file));
        os->precision(10);
        os() << header.c_str() << endl;
    }
    return os;
}


Foam::autoPtr<Foam::OFstream> Foam::functionObjects::openContinuedCsv
(
    const Time& time,
    const word& name,
    const word& file,
    const string& header
)
{
    const fileName directory(outputDirectory(time, name));
    // Half a step either way: the directory names and the rows' times are
    // rounded, and consecutive steps are a whole step apart.
    const scalar start = time.startTime().value();
    const scalar tolerance = 0.5*time.deltaTValue();

    DynamicList<std::string> rows;
    if (Pstream::master())
    {
        // The directory of the latest earlier start. readDir on the master
        // alone: Time's findTimes synchronises across the processors.
        fileName earlier;
        scalar earlierStart = -GREAT;
        for (const fileName& d : readDir(directory.path(), fileName::DIRECTORY))
        {
            scalar t;
            if (readScalar(d, t) && t < start - tolerance && t > earlierStart)
            {
                earlierStart = t;
                earlier = directory.path()/d/file;
            }
        }
        if (earlier.empty() || !isFile(earlier))
        {
            WarningInFunction
                << directory/file << " holds no rows before t = " << start
                << ": there is no earlier run's " << file << " in " << directory.path()
                << " to carry on from" << endl;
        }
        else
        {
            IFstream is(earlier);
            std::string line;
            const bool sameColumns = is.getLine(line).good() && line == header;
            if (!sameColumns)
            {
                WarningInFunction
                    << directory/file << " holds no rows before t = " << start
                    << ": " << earlier << " has other columns (" << line.c_str() << ")"
                    << endl;
            }
            const auto columns = std::count(header.begin(), header.end(), ',');
            scalar t = 0;
            while (sameColumns && is.getLine(line).good())
            {
                if
                (
                    std::count(line.begin(), line.end(), ',') == columns
                 && readScalar(line.substr(0, line.find(',')), t)
                 && t < start + tolerance
                )
                {
                    rows.append(line);
                }
            }
        }
    }

    autoPtr<OFstream> os(openCsv(directory/file, header));
    for (const std::string& row : rows)
    {
        os() << row.c_str() << nl;
    }
    if (os.valid())
    {
        os->flush();
    }
    return os;
}


Foam::functionObjects::scanTrackFunctionObject::scanTrackFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    outputDir_(outputDirectory(runTime, name))
{
    const IOdictionary heatSource
    (
        IOobject
        (
            "heatSourceProperties", runTime.constant(), mesh_,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    path_.reset(new scanPath(heatSource.get<fileName>("scanPath")));
}


Foam::label Foam::functionObjects::scanTrackFunctionObject::stepTrack() const
{
    const scalar t = beamTime();
    label track = 0;
    for (const scanPath::segment& s : path_->segments())
    {
        if (s.track > 0 && s.startTime <= t)
        {
            track = max(track, s.track);
        }
    }
    return track;
}
