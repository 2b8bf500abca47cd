namespace MmiFixture.PrivateLib;

public static class Greeter
{
    public static string Greet(string name) => $"hello {name} from the private library";
}
