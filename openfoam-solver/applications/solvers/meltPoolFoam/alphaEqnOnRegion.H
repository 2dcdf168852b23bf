// interFoam's alpha equation (alphaEqnSubCycle.H from the source tree) on
// the flow region (flowRegion.H): outside it no flux crosses a face and the
// metal fraction stays. The names it uses are the region's within the
// block; its interface normal (for the compression flux) is an
// interfaceProperties of the region's metal fraction.
{
    if (alphaApplyPrevCorr)
    {
        FatalIOErrorInFunction(alphaControls)
            << "alphaApplyPrevCorr yes: the previous step's compression flux"
            << " lives on the flow region of its step, which the region's"
            << " rebuilds change; set it no, or remove flowRegion from"
            << " fvSolution's PIMPLE" << exit(FatalIOError);
    }
    // The metal fraction's old time, which the temperature equation takes:
    // the whole-mesh alpha equation keeps it by its ddt, here it is kept
    // before the region's values are copied in.
    alpha1.oldTime();
    flowCells->mesh().setFluxRequired(alpha1.name());
    volScalarField regionAlpha1(flowCells->toRegion(alpha1));
    volScalarField regionAlpha2(alpha2.name(), scalar(1) - regionAlpha1);
    const surfaceScalarField regionPhi(flowCells->toRegion(phi));
    const volVectorField regionU(flowCells->toRegion(U));
    surfaceScalarField regionAlphaPhi10(flowCells->toRegion(alphaPhi10));
    surfaceScalarField regionRhoPhi(flowCells->toRegion(rhoPhi));
    volScalarField regionRho(flowCells->toRegion(rho));
    interfaceProperties regionInterface(regionAlpha1, regionU, mixture);
    tmp<surfaceScalarField> regionAlphaPhi1Corr0;
    {
        const fvMesh& mesh = flowCells->mesh();
        volScalarField& alpha1 = regionAlpha1;
        volScalarField& alpha2 = regionAlpha2;
        const surfaceScalarField& phi = regionPhi;
        const volVectorField& U = regionU;
        surfaceScalarField& alphaPhi10 = regionAlphaPhi10;
        surfaceScalarField& rhoPhi = regionRhoPhi;
        volScalarField& rho = regionRho;
        interfaceProperties& mixture = regionInterface;
        tmp<surfaceScalarField>& talphaPhi1Corr0 = regionAlphaPhi1Corr0;
        #include "alphaEqnSubCycle.H"
    }
    flowCells->toMesh(regionAlpha1, alpha1);
    alpha1.correctBoundaryConditions();
    alpha2 = scalar(1) - alpha1;
    alphaPhi10 = dimensionedScalar(alphaPhi10.dimensions(), Zero);
    flowCells->toMesh(regionAlphaPhi10, alphaPhi10);
    rhoPhi = dimensionedScalar(rhoPhi.dimensions(), Zero);
    flowCells->toMesh(regionRhoPhi, rhoPhi);
    rho == alpha1*rho1 + alpha2*rho2;
}
