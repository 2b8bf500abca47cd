namespace MmiFixture.SharedLib;

public static class LibraryVersion
{
    public static string Text => "two";
}
