#include "meltingModel.H"

Foam::meltingModel::meltingModel(const dictionary& metalDict)
:
    solidus_(metalDict.get<scalar>("solidus")),
    liquidus_(metalDict.get<scalar>("liquidus")),
    latentHeat_(metalDict.get<scalar>("latentHeat")),
    darcyConstant_(metalDict.get<scalar>("darcyConstant")),
    darcyEpsilon_(metalDict.lookupOrDefault<scalar>("darcyEpsilon", 1e-3))
{
    if (!(liquidus_ > solidus_))
    {
        FatalIOErrorInFunction(metalDict)
            << "liquidus " << liquidus_ << " must be above solidus " << solidus_
            << " (for a pure metal, use a narrow mushy range, e.g. Tm -/+ 0.5 K)"
            << exit(FatalIOError);
    }
    if (latentHeat_ < 0 || darcyConstant_ < 0 || darcyEpsilon_ <= 0)
    {
        FatalIOErrorInFunction(metalDict)
            << "latentHeat and darcyConstant must be >= 0 and darcyEpsilon > 0"
            << exit(FatalIOError);
    }
}


Foam::scalar Foam::meltingModel::liquidFraction(const scalar T) const
{
    return min(max((T - solidus_)/(liquidus_ - solidus_), scalar(0)), scalar(1));
}


Foam::tmp<Foam::volScalarField> Foam::meltingModel::liquidFraction
(
    const volScalarField& T
) const
{
    tmp<volScalarField> tf
    (
        new volScalarField
        (
            IOobject
            (
                "equilibriumLiquidFraction",
                T.time().timeName(),
                T.mesh(),
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            T.mesh(),
            dimensionedScalar(dimless, Zero)
        )
    );
    volScalarField& f = tf.ref();
    forAll(f, i)
    {
        f[i] = liquidFraction(T[i]);
    }
    forAll(f.boundaryField(), patchi)
    {
        forAll(f.boundaryField()[patchi], facei)
        {
            f.boundaryFieldRef()[patchi][facei] =
                liquidFraction(T.boundaryField()[patchi][facei]);
        }
    }
    return tf;
}


Foam::scalar Foam::meltingModel::temperature(const scalar f) const
{
    return solidus_ + f*(liquidus_ - solidus_);
}


Foam::tmp<Foam::volScalarField::Internal> Foam::meltingModel::slope
(
    const volScalarField& T,
    const volScalarField& f
) const
{
    tmp<volScalarField::Internal> ts
    (
        new volScalarField::Internal
        (
            IOobject("liquidFractionSlope", T.time().timeName(), T.mesh()),
            T.mesh(),
            dimensionedScalar(dimless/dimTemperature, Zero)
        )
    );
    scalarField& s = ts.ref().field();
    forAll(s, i)
    {
        s[i] = slope(T[i], f[i]);
    }
    return ts;
}


Foam::scalar Foam::meltingModel::slope(const scalar T, const scalar f) const
{
    const bool melting = f < 1 && T > solidus_;
    const bool freezing = f > 0 && T < liquidus_;
    return melting || freezing ? 1/(liquidus_ - solidus_) : 0;
}


Foam::tmp<Foam::volScalarField> Foam::meltingModel::darcyCoefficient
(
    const volScalarField& f
) const
{
    const dimensionedScalar C("darcyConstant", dimDensity/dimTime, darcyConstant_);
    return C*sqr(1 - f)/(pow3(f) + darcyEpsilon_);
}
