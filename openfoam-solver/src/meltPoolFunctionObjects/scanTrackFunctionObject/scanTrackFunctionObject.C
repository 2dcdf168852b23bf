#include "scanTrackFunctionObject.H"
#include "IOdictionary.H"
#include "fvMesh.H"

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
