#include "surfaceHeatLosses.H"
#include "fvcGrad.H"
#include "fvmSup.H"
#include "UIndirectList.H"

const Foam::word Foam::surfaceHeatLosses::powerPrefix("surfaceHeatLoss:");


Foam::surfaceHeatLosses::surfaceHeatLosses
(
    const dictionary& surfaceProperties,
    const dictionary& metalDict,
    const interfaceWeight& weight
)
:
    weight_(weight),
    loss_
    (
        IOobject("surfaceHeatLoss", weight.alpha().time().timeName(), weight.alpha().mesh()),
        weight.alpha().mesh(),
        dimensionedScalar(dimPower/dimVolume, Zero)
    )
{
    const dictionary losses(surfaceProperties.subOrEmptyDict("heatLosses"));
    for (const entry& e : losses)
    {
        if (e.isDict())
        {
            models_.append(surfaceHeatLossModel::New(e.keyword(), e.dict(), metalDict));
            powers_.append
            (
                new uniformDimensionedScalarField
                (
                    IOobject(powerPrefix + e.keyword(), weight.alpha().time().timeName(), weight.alpha().mesh()),
                    dimensionedScalar(dimPower, Zero)
                )
            );
        }
    }
    if (models_.empty())
    {
        Info<< "No surface heat losses (constant/surfaceProperties: heatLosses)" << endl;
        return;
    }
    loss_.writeOpt() = IOobject::AUTO_WRITE;
    if (losses.found("visibleFrom"))
    {
        const vector towardsSurroundings(normalised(losses.get<vector>("visibleFrom")));
        grid_.reset
        (
            new uniformGrid
            (
                weight_.alpha().mesh(),
                "'visibleFrom' of heatLosses in " + surfaceProperties.name(),
                "no 'visibleFrom' (every surface loses heat)"
            )
        );
        view_.reset(new columnShadow(grid_(), -towardsSurroundings, losses, "visibleFrom"));
    }
    rates_.setSize(models_.size());
    slopes_.setSize(models_.size());
}


void Foam::surfaceHeatLosses::correct()
{
    if (models_.empty())
    {
        return;
    }
    surfaceWeight_ = weight_.cellWeight(fvc::grad(weight_.alpha()));
    if (view_.valid())
    {
        // What the surface sees of the surroundings past the metal beyond
        // the cell next to it (that cell is the surface's own interface).
        const scalarField seen
        (
            view_->reaching(grid_->gather(weight_.alpha().primitiveField(), view_->reach()), 1)
        );
        surfaceWeight_ *= UIndirectList<scalar>(seen, grid_->gridIndex())();
    }
}


Foam::tmp<Foam::fvScalarMatrix> Foam::surfaceHeatLosses::sink(const volScalarField& T)
{
    if (models_.empty())
    {
        return tmp<fvScalarMatrix>(new fvScalarMatrix(T, dimPower));
    }
    const scalarField& weight = surfaceWeight_;
    linearisationTemperature_ = T.primitiveField();

    volScalarField::Internal slope
    (
        IOobject("surfaceHeatLossSlope", T.time().timeName(), T.mesh()),
        T.mesh(),
        dimensionedScalar(dimPower/dimVolume/dimTemperature, Zero)
    );
    volScalarField::Internal explicitPart
    (
        IOobject("surfaceHeatLossExplicit", T.time().timeName(), T.mesh()),
        T.mesh(),
        dimensionedScalar(dimPower/dimVolume, Zero)
    );
    forAll(models_, i)
    {
        scalarField& rate = rates_[i];
        scalarField& slopeI = slopes_[i];
        rate.setSize(weight.size());
        slopeI.setSize(weight.size());
        forAll(weight, celli)
        {
            const scalar Tc = linearisationTemperature_[celli];
            rate[celli] = weight[celli]*models_[i].flux(Tc);
            slopeI[celli] = weight[celli]*models_[i].fluxSlope(Tc);
        }
        slope.field() += slopeI;
        explicitPart.field() += rate - slopeI*linearisationTemperature_;
    }
    return fvm::Sp(slope, T) + explicitPart;
}


void Foam::surfaceHeatLosses::correctPowers(const volScalarField& T)
{
    if (models_.empty())
    {
        return;
    }
    const scalarField& V = T.mesh().V().field();
    const scalarField dT(T.primitiveField() - linearisationTemperature_);
    scalarField& loss = loss_.primitiveFieldRef();
    loss = 0;
    Info<< "Surface heat losses [W]:";
    forAll(models_, i)
    {
        const scalarField lossI(rates_[i] + slopes_[i]*dT);
        loss += lossI;
        powers_[i].value() = gSum(V*lossI);
        Info<< ' ' << models_[i].name() << ' ' << powers_[i].value();
    }
    Info<< endl;
    loss_.correctBoundaryConditions();
}
