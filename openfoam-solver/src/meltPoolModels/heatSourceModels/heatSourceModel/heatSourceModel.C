#include "heatSourceModel.H"

namespace Foam
{
    defineTypeNameAndDebug(heatSourceModel, 0);
    defineRunTimeSelectionTable(heatSourceModel, dictionary);
}


Foam::heatSourceModel::heatSourceModel
(
    const word& type,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    mesh_(mesh),
    dict_(dict),
    coeffs_(dict_.optionalSubDict(type + "Coeffs")),
    absorption_(absorptionModel::New(dict_)),
    path_(dict_.get<fileName>("scanPath")),
    absorbedPower_(0)
{}


Foam::autoPtr<Foam::heatSourceModel> Foam::heatSourceModel::New(const fvMesh& mesh)
{
    IOobject io
    (
        "heatSourceProperties",
        mesh.time().constant(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        Info<< "No constant/heatSourceProperties: no laser" << endl;
        return nullptr;
    }
    const IOdictionary dict(io);
    const word type(dict.get<word>("heatSource"));
    Info<< "Selecting heat source " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup(dict, "heatSource", type, *dictionaryConstructorTablePtr_)
            << exit(FatalIOError);
    }
    return autoPtr<heatSourceModel>(cstrIter()(type, dict, mesh));
}


Foam::tmp<Foam::volScalarField::Internal> Foam::heatSourceModel::powerDensity
(
    const interfaceWeight& surface,
    const scalar t0,
    const scalar t1
) const
{
    const scanPath::exposure beam = path_.exposureBetween(t0, t1);
    const scalar power = absorption_->absorbedFraction()*beam.energy/(t1 - t0);
    tmp<volScalarField::Internal> tq
    (
        new volScalarField::Internal
        (
            IOobject("laserPowerDensity", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar(dimPower/dimVolume, Zero)
        )
    );
    absorbedPower_ = 0;
    if (power <= 0)
    {
        return tq;
    }

    const tmp<volScalarField::Internal> tw(weight(surface, beam.centre));
    const scalar integral = gSum(tw().field()*mesh_.V().field());
    if (integral > VSMALL)
    {
        tq.ref().field() = tw().field()*(power/integral);
        absorbedPower_ = power;
    }
    return tq;
}
