// The highest temperature each cell has reached: where the metal melted,
// for the pictures of a layer (workflow/pbf_study/render_layer.py) after
// it has solidified. Read at a restart, so that it covers the whole melt;
// at the first start it is the initial T. Calculated patches (constraint
// patches keep their type): it is a record, not a boundary-value problem.
Info<< "Reading field peakTemperature if present, else T\n" << endl;
volScalarField peakTemperature
(
    IOobject
    (
        "peakTemperature", runTime.timeName(), mesh,
        IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE
    ),
    T,
    calculatedFvPatchScalarField::typeName
);
