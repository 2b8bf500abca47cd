// A co-simulator in one page: find an MMU through the MMI register, open a session on the adapter that offers it,
// and step it until it raises 'end'. Usage: cosim-client [--register ip:port] [--mmu ID]
using System.Globalization;
using MMICSharp.Clients;
using MMICSharp.Common;
using MMIStandard;

var registerText = Arg("--register") ?? "127.0.0.1:9009";
var mmuId = Arg("--mmu") ?? "mmi.net:NodAndShake/1.0";
if (!MIPAddress.TryParse(registerText, out var registerAddress, out var error))
{
    Console.Error.WriteLine(error);
    return 2;
}

// 1. The register knows every MMU and which adapters offer it.
await using var register = new MMIRegisterServiceClient(registerAddress!);
var offered = await register.GetAvailableMMUs(string.Empty);
var (description, adapters) = offered.FirstOrDefault(m => string.Equals(m.Key.ID, mmuId, StringComparison.Ordinal));
if (description is null || adapters is not { Count: > 0 })
{
    Console.Error.WriteLine($"No adapter offers {mmuId}; available: {string.Join(", ", offered.Keys.Select(d => d.ID))}");
    return 1;
}

// 2. One session per avatar, named "<scene>:<avatar>"; the adapter creates an MMU instance in it.
await using var adapter = new MMIAdapterClient(adapters[0]);
var avatar = DefaultAvatar.Create("avatar");
var session = $"{await register.CreateSessionID([])}:{avatar.AvatarID}";
await adapter.CreateSession(session);
await adapter.LoadMMUs([mmuId], session);
Check(await adapter.Initialize(avatar, [], mmuId, session), "Initialize");

// 3. The engine keeps the avatar's posture; it starts as the skeleton's zero posture.
var skeleton = new IntermediateSkeleton();
skeleton.InitializeAnthropometry(avatar);
var posture = skeleton.GetCurrentPostureValues(avatar.AvatarID);
var instruction = new MInstruction("nod", "Nod", description.MotionType) { Properties = new(StringComparer.Ordinal) { ["Response"] = "1" } };
Check(await adapter.AssignInstruction(instruction, new MSimulationState(posture, posture), mmuId, session), "AssignInstruction");

// 4. Step at 30 Hz until the MMU says the instruction ended; apply each result and read the neck angle.
const double dt = 1.0 / 30;
for (var frame = 1; frame <= 30 * 20; frame++)
{
    var result = await adapter.DoStep(dt, new MSimulationState(posture, posture), mmuId, session);
    posture = result.Posture;
    skeleton.SetChannelData(posture);
    var neck = MQuaternionExtensions.ToEuler(skeleton.GetLocalJointRotation(avatar.AvatarID, MJointType.C4C5Joint));
    var events = string.Join(" ", (result.Events ?? []).Select(e => e.Type));
    Console.WriteLine(string.Create(CultureInfo.InvariantCulture, $"frame {frame,3}  t={frame * dt:0.000} s  neck x={neck.X,8:0.00} y={neck.Y,8:0.00} z={neck.Z,8:0.00}  {events}"));
    if (result.Events?.Any(e => string.Equals(e.Type, mmiConstants.MSimulationEvent_End, StringComparison.Ordinal)) == true)
    {
        await adapter.CloseSession(session);
        Console.WriteLine("end");
        return 0;
    }
}

Console.Error.WriteLine("The MMU did not end within 20 s.");
return 1;

string? Arg(string name) => Array.IndexOf(args, name) is var i and >= 0 && i + 1 < args.Length ? args[i + 1] : null;

static void Check(MBoolResponse response, string call)
{
    if (!response.Successful)
    {
        throw new InvalidOperationException($"{call} failed: {string.Join(" ", response.LogData ?? [])}");
    }
}
