// The flow Courant number of the cells that hold metal (alpha above 0.01,
// the lower bound of interFoam's nearInterface): the melt, the interface
// and the solid. With controlDict's `courantCells metal` setDeltaT.H holds
// it to maxCo and the whole domain's (CourantNo.H's CoNum: the gas, at the
// metal surface too) only to maxGasCo: the gas needs to be stable, not
// time-accurate (see setDeltaT.H).
// Computed only where it is used: steps that solve the flow (selectStep.H).
const word courantCells =
    runTime.controlDict().lookupOrDefault<word>("courantCells", "all");
if (courantCells != "all" && courantCells != "metal")
{
    FatalIOErrorInFunction(runTime.controlDict())
        << "courantCells " << courantCells << ": expected all (interFoam's"
        << " flow Courant limit over every cell) or metal (over the cells"
        << " that hold metal, the gas held to maxGasCo)"
        << exit(FatalIOError);
}
scalar metalCoNum = CoNum;
if (flowStep && courantCells == "metal")
{
    const scalarField holdsMetal(pos(alpha1.primitiveField() - 0.01));
    const scalarField sumPhi(fvc::surfaceSum(mag(phi))().primitiveField());
    metalCoNum = 0.5*gMax(holdsMetal*sumPhi/mesh.V().field())*runTime.deltaTValue();
    Info<< "Courant Number of the cells that hold metal: " << metalCoNum << endl;
}
