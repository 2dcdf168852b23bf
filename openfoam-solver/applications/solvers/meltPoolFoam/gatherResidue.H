// The clean-up of the residue (residueGathering.H), after the alpha
// equation: its flux joins the metal flux alphaPhi10 and the mass flux
// rhoPhi, so that the momentum equation sees the mass it moves and TEqn.H
// advects the metal's enthalpy with it.
if (residueGatherer.valid())
{
    const surfaceScalarField gatheringFlux
    (
        residueGatherer->flux(alpha1, T, runTime.deltaT())
    );
    alpha1.primitiveFieldRef() -=
        runTime.deltaTValue()*fvc::surfaceIntegrate(gatheringFlux)().primitiveField();
    alpha1.correctBoundaryConditions();
    alpha2 = scalar(1) - alpha1;
    alphaPhi10 += gatheringFlux;
    rhoPhi += gatheringFlux*(rho1 - rho2);
    rho == alpha1*rho1 + alpha2*rho2;
    Info<< "Residue gathered: " << residueGatherer->moved() << " m^3 so far" << endl;
}
