#include "absorptionModel.H"

namespace Foam
{
    defineTypeNameAndDebug(absorptionModel, 0);
    defineRunTimeSelectionTable(absorptionModel, dictionary);
}


Foam::autoPtr<Foam::absorptionModel> Foam::absorptionModel::New(const dictionary& dict)
{
    const word type(dict.get<word>("absorption"));
    Info<< "Selecting laser absorption " << type << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup(dict, "absorption", type, *dictionaryConstructorTablePtr_)
            << exit(FatalIOError);
    }
    return autoPtr<absorptionModel>(cstrIter()(dict));
}
