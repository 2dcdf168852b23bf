FoamFile
{
    version     2.0;
    format      ascii;
    class       volScalarField;
    object      alpha.metal;
}
dimensions      [0 0 0 0 0 0 0];
internalField   uniform 1;
boundaryField
{
    left    { type zeroGradient; }
    right   { type inletOutlet; inletValue uniform 1; value uniform 1; }
    bottom  { type zeroGradient; }
    top     { type zeroGradient; }
    frontAndBack { type empty; }
}
