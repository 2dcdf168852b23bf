#include "energyBalance.H"
#include "scanTrackFunctionObject.H"
#include "addToRunTimeSelectionTable.H"
#include "uniformDimensionedFields.H"
#include "IOdictionary.H"
#include "surfaceHeatLosses.H"

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(energyBalance, 0);
    addToRunTimeSelectionTable(functionObject, energyBalance, dictionary);
}
}

namespace
{
    // Reference temperature of the enthalpies; differences do not depend on it.
    const Foam::scalar referenceTemperature = 298.0;
}


Foam::functionObjects::energyBalance::energyBalance
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    metalDensity_(0),
    gasDensity_(0),
    started_(false),
    initialEnthalpy_(0),
    initialMetalMass_(0),
    absorbedEnergy_(0),
    boundaryEnergy_(0),
    heldCellMaxT_(0),
    laserPower_(0),
    boundaryHeatFlow_(0),
    enthalpy_(0),
    metalMass_(0)
{
    read(dict);
}


void Foam::functionObjects::energyBalance::readMaterial()
{
    const dictionary& transport = mesh_.lookupObject<IOdictionary>("transportProperties");
    const wordList phases(transport.get<wordList>("phases"));
    metalName_ = phases[0];
    gasName_ = phases[1];
    const dictionary& metalDict = transport.subDict(metalName_);
    const dictionary& gasDict = transport.subDict(gasName_);
    metalDensity_ = metalDict.get<scalar>("rho");
    gasDensity_ = gasDict.get<scalar>("rho");
    metal_.reset(new phaseThermo(metalName_, metalDict));
    gas_.reset(new phaseThermo(gasName_, gasDict));
    melting_.reset(new meltingModel(metalDict));
}


bool Foam::functionObjects::energyBalance::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    return true;
}


Foam::scalar Foam::functionObjects::energyBalance::enthalpy
(
    const volScalarField& alpha,
    const volScalarField& T,
    const volScalarField& liquidFraction
) const
{
    const scalarField hMetal(metal_->sensibleEnthalpy(T.primitiveField(), referenceTemperature));
    const scalarField hGas(gas_->sensibleEnthalpy(T.primitiveField(), referenceTemperature));
    const scalarField& a = alpha.primitiveField();
    return gSum
    (
        mesh_.V().field()
       *(
            a*metalDensity_*(hMetal + melting_->latentHeat()*liquidFraction.primitiveField())
          + (1 - a)*gasDensity_*hGas
        )
    );
}


Foam::scalar Foam::functionObjects::energyBalance::metalMass(const volScalarField& alpha) const
{
    return metalDensity_*gSum(mesh_.V().field()*alpha.primitiveField());
}


bool Foam::functionObjects::energyBalance::execute()
{
    if (!started_)
    {
        readMaterial();
    }
    const volScalarField& alpha = mesh_.lookupObject<volScalarField>("alpha." + metalName_);
    const volScalarField& T = mesh_.lookupObject<volScalarField>("T");
    const volScalarField& f = mesh_.lookupObject<volScalarField>("liquidFraction");
    const volScalarField& kappa = mesh_.lookupObject<volScalarField>("kappa");

    if (!started_)
    {
        // The fields before the first step, or, in a run restarted from a
        // written time, the totals kept in that time's state.
        const bool restarted = getProperty("initialEnthalpy", initialEnthalpy_);
        if (!restarted)
        {
            initialEnthalpy_ = enthalpy(alpha.oldTime(), T.oldTime(), f.oldTime());
            initialMetalMass_ = metalMass(alpha.oldTime());
        }
        started_ = true;

        string lossColumns;
        for (const word& power : mesh_.sortedNames<uniformDimensionedScalarField>())
        {
            if (power.starts_with(surfaceHeatLosses::powerPrefix))
            {
                const word loss(power.substr(surfaceHeatLosses::powerPrefix.size()));
                lossNames_.append(loss);
                lossColumns += loss + "Loss_W," + loss + "LossEnergy_J,";
            }
        }
        lossPowers_.setSize(lossNames_.size(), Zero);
        lossEnergies_.setSize(lossNames_.size(), Zero);
        if (restarted)
        {
            initialMetalMass_ = getProperty<scalar>("initialMetalMass");
            absorbedEnergy_ = getProperty<scalar>("absorbedEnergy");
            boundaryEnergy_ = getProperty<scalar>("boundaryEnergy");
            heldCellMaxT_ = getProperty<scalar>("heldCellMaxT");
            forAll(lossNames_, i)
            {
                lossEnergies_[i] = getProperty<scalar>(lossNames_[i] + "LossEnergy");
            }
        }

        csv_ = openCsv
        (
            outputDirectory(time_, name())/"energyBalance.csv",
            "time,deltaT,laserPower_W,boundaryHeatFlow_W,absorbedEnergy_J,"
            "boundaryEnergy_J,heldCellMaxT_K," + lossColumns + "enthalpyChange_J,imbalance_J,"
            "relativeImbalance,metalMass_kg,relativeMetalMassChange"
        );
    }

    const scalar dt = time_.deltaTValue();
    laserPower_ = 0;
    if (mesh_.foundObject<uniformDimensionedScalarField>("laserAbsorbedPower"))
    {
        laserPower_ = mesh_.lookupObject<uniformDimensionedScalarField>("laserAbsorbedPower").value();
    }

    boundaryHeatFlow_ = 0;
    forAll(T.boundaryField(), patchi)
    {
        const fvPatchScalarField& Tp = T.boundaryField()[patchi];
        if (!Tp.coupled())
        {
            boundaryHeatFlow_ += gSum
            (
                kappa.boundaryField()[patchi]*Tp.snGrad()
               *static_cast<const scalarField&>(mesh_.magSf().boundaryField()[patchi])
            );
            if (Tp.fixesValue())
            {
                heldCellMaxT_ = max(heldCellMaxT_, max(Tp.patchInternalField()()));
            }
        }
    }
    reduce(heldCellMaxT_, maxOp<scalar>());

    forAll(lossNames_, i)
    {
        lossPowers_[i] = mesh_.lookupObject<uniformDimensionedScalarField>
        (
            surfaceHeatLosses::powerPrefix + lossNames_[i]
        ).value();
    }

    // Implicit Euler: the fluxes of the step are those at its end.
    absorbedEnergy_ += laserPower_*dt;
    boundaryEnergy_ += boundaryHeatFlow_*dt;
    lossEnergies_ += lossPowers_*dt;
    enthalpy_ = enthalpy(alpha, T, f);
    metalMass_ = metalMass(alpha);

    // Written with the fields (uniform/functionObjects), for a restart.
    if (time_.writeTime())
    {
        setProperty("initialEnthalpy", initialEnthalpy_);
        setProperty("initialMetalMass", initialMetalMass_);
        setProperty("absorbedEnergy", absorbedEnergy_);
        setProperty("boundaryEnergy", boundaryEnergy_);
        setProperty("heldCellMaxT", heldCellMaxT_);
        forAll(lossNames_, i)
        {
            setProperty(lossNames_[i] + "LossEnergy", lossEnergies_[i]);
        }
    }
    return true;
}


bool Foam::functionObjects::energyBalance::write()
{
    if (!started_)
    {
        return true;
    }
    const scalar change = enthalpy_ - initialEnthalpy_;
    const scalar lostEnergy = sum(lossEnergies_);
    const scalar imbalance = change - absorbedEnergy_ - boundaryEnergy_ + lostEnergy;
    const scalar scale = max(absorbedEnergy_, mag(change));
    const scalar relative = scale > VSMALL ? imbalance/scale : 0;
    const scalar massChange = metalMass_/initialMetalMass_ - 1;

    Log << type() << " " << name() << ": absorbed " << absorbedEnergy_
        << " J, boundaries " << boundaryEnergy_ << " J, surface losses " << lostEnergy
        << " J, enthalpy change " << change
        << " J, relative imbalance " << relative << ", metal mass change "
        << massChange << endl;

    if (Pstream::master())
    {
        csv_()
            << time_.value() << ',' << time_.deltaTValue() << ',' << laserPower_ << ','
            << boundaryHeatFlow_ << ',' << absorbedEnergy_ << ',' << boundaryEnergy_ << ','
            << heldCellMaxT_ << ',';
        forAll(lossNames_, i)
        {
            csv_() << lossPowers_[i] << ',' << lossEnergies_[i] << ',';
        }
        csv_()
            << change << ',' << imbalance << ',' << relative << ',' << metalMass_ << ','
            << massChange << endl;
    }
    return true;
}
