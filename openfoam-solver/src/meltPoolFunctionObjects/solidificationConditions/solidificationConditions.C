#include "solidificationConditions.H"
#include "addToRunTimeSelectionTable.H"
#include "fvcGrad.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(solidificationConditions, 0);
    addToRunTimeSelectionTable(functionObject, solidificationConditions, dictionary);
}
}


namespace
{
    // The quantities of the statistics, in tracks_' order.
    const char* const quantities[3] = {"G", "R", "CoolingRate"};
}


Foam::functionObjects::solidificationConditions::solidificationConditions
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    scanTrackFunctionObject(name, runTime, dict),
    tracks_(path_->nTracks()),
    events_
    (
        openCsv
        (
            outputDir_/"solidification.csv",
            "time,track,x,y,z,G_K_per_m,R_m_per_s,coolingRate_K_per_s"
        )
    )
{
    // Restarted from a written time: the statistics until then.
    forAll(tracks_, i)
    {
        forAll(tracks_[i], q)
        {
            statistics& s = tracks_[i][q];
            const word key(trackKey(i) + quantities[q]);
            if (getProperty(key + "Count", s.count))
            {
                s.sum = getProperty<scalar>(key + "Sum");
                s.min = getProperty<scalar>(key + "Min");
                s.max = getProperty<scalar>(key + "Max");
            }
        }
    }
}


bool Foam::functionObjects::solidificationConditions::execute()
{
    const volScalarField& alpha = mesh_.lookupObject<volScalarField>("alpha.metal");
    const volScalarField& f = mesh_.lookupObject<volScalarField>("liquidFraction");
    const volScalarField& T = mesh_.lookupObject<volScalarField>("T");
    const scalarField& fOld = f.oldTime().primitiveField();
    const scalarField& TOld = T.oldTime().primitiveField();
    const scalar dt = time_.deltaTValue();
    const scalar t = time_.value();

    const label track = stepTrack();

    const volVectorField gradT(fvc::grad(T));
    // Packed events: x y z G R coolingRate.
    List<scalarList> events(Pstream::nProcs());
    DynamicList<scalar> local;
    forAll(f, celli)
    {
        if (alpha[celli] > 0.5 && fOld[celli] >= 0.5 && f[celli] < 0.5)
        {
            const scalar G = mag(gradT[celli]);
            const scalar cooling = (TOld[celli] - T[celli])/dt;
            const scalar R = G > VSMALL ? cooling/G : 0;
            const point& c = mesh_.C()[celli];
            local.append({c.x(), c.y(), c.z(), G, R, cooling});
        }
    }
    events[Pstream::myProcNo()] = std::move(local);
    Pstream::gatherList(events);

    if (Pstream::master())
    {
        for (const scalarList& list : events)
        {
            for (label i = 0; i + 5 < list.size(); i += 6)
            {
                if (track > 0)
                {
                    for (label q = 0; q < 3; ++q)
                    {
                        tracks_[track - 1][q].add(list[i + 3 + q]);
                    }
                }
                events_()
                    << t << ',' << track << ',' << list[i] << ',' << list[i + 1] << ','
                    << list[i + 2] << ',' << list[i + 3] << ',' << list[i + 4] << ','
                    << list[i + 5] << nl;
            }
        }
        events_().flush();
    }
    return true;
}


bool Foam::functionObjects::solidificationConditions::write()
{
    // The master's statistics are the ones kept (the state file is the
    // master's).
    forAll(tracks_, i)
    {
        forAll(tracks_[i], q)
        {
            const statistics& s = tracks_[i][q];
            const word key(trackKey(i) + quantities[q]);
            setProperty(key + "Count", s.count);
            setProperty(key + "Sum", s.sum);
            setProperty(key + "Min", s.min);
            setProperty(key + "Max", s.max);
        }
    }
    if (Pstream::master())
    {
        autoPtr<OFstream> os
        (
            openCsv
            (
                outputDir_/"tracks.csv",
                "track,events,G_mean,G_min,G_max,R_mean,R_min,R_max,"
                "coolingRate_mean,coolingRate_min,coolingRate_max"
            )
        );
        forAll(tracks_, i)
        {
            os() << i + 1 << ',' << tracks_[i][0].count;
            for (const statistics& s : tracks_[i])
            {
                os() << ',' << s.mean() << ',' << (s.count ? s.min : 0) << ',' << (s.count ? s.max : 0);
            }
            os() << nl;
        }
    }
    return true;
}
