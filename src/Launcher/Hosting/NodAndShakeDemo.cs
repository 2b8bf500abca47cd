using System.Globalization;
using System.Text.Json;
using CsvHelper;
using MMICSharp.Clients;
using MMICSharp.Common;
using MMIStandard;

namespace MMILauncher.Hosting;

/// <summary>
/// The demo the README's first command runs until the co-simulator arrives: a scripted client that finds NodAndShake
/// through the register, opens a session on the adapter that offers it, nods and then shakes the default avatar's head
/// at 30 frames per second, and writes the neck angles and events.
/// </summary>
internal static class NodAndShakeDemo
{
    public const string MmuId = "mmi.net:NodAndShake/1.0";

    public sealed record Outcome(string CsvPath, string EventsPath, int Frames, IReadOnlyList<string> Events, MIPAddress Adapter);

    public static async Task<Outcome> RunAsync(MIPAddress registerAddress, string outputFolder, TextWriter console, TimeSpan waitForMmu, CancellationToken token)
    {
        await using var register = new MMIRegisterServiceClient(registerAddress);
        var adapterAddress = await FindAdapterAsync(register, waitForMmu, token).ConfigureAwait(false);
        console.WriteLine($"NodAndShake is offered by the adapter at {adapterAddress.Address}:{adapterAddress.Port}.");

        await using var adapter = new MMIAdapterClient(adapterAddress);
        const string avatarId = "demo-avatar";
        var session = $"{await register.CreateSessionID([], token).ConfigureAwait(false)}:{avatarId}";
        var avatar = DefaultAvatar.Create(avatarId);
        Require(await adapter.CreateSession(session, token).ConfigureAwait(false), "CreateSession");
        var loaded = await adapter.LoadMMUs([MmuId], session, token).ConfigureAwait(false);
        if (!loaded.ContainsKey(MmuId))
        {
            throw new InvalidOperationException($"The adapter at {adapterAddress.Address}:{adapterAddress.Port} did not load {MmuId}.");
        }

        Require(await adapter.Initialize(avatar, [], MmuId, session, token).ConfigureAwait(false), "Initialize");
        var skeleton = new IntermediateSkeleton();
        skeleton.InitializeAnthropometry(avatar);
        var posture = skeleton.GetCurrentPostureValues(avatarId);

        Directory.CreateDirectory(outputFolder);
        var csvPath = Path.Combine(outputFolder, "nod-and-shake.csv");
        var eventsPath = Path.Combine(outputFolder, "events.jsonl");
        await using var csvWriter = new StreamWriter(csvPath);
        await using var csv = new CsvWriter(csvWriter, CultureInfo.InvariantCulture);
        await using var eventsWriter = new StreamWriter(eventsPath);
        csv.WriteField("frame");
        csv.WriteField("time_s");
        csv.WriteField("instruction");
        // Euler angles of the neck's local rotation (Unity convention, degrees); which axis nods depends on the joint frame.
        csv.WriteField("neck_x_deg");
        csv.WriteField("neck_y_deg");
        csv.WriteField("neck_z_deg");
        csv.WriteField("events");
        await csv.NextRecordAsync().ConfigureAwait(false);

        const double dt = 1.0 / 30;
        var frame = 0;
        var seen = new List<string>();
        foreach (var (id, response) in new[] { ("nod", "1"), ("shake", "0") })
        {
            var instruction = new MInstruction(id, id == "nod" ? "Nod (yes)" : "Shake (no)", "Pose/NodAndShake") { Properties = new() { ["Response"] = response } };
            Require(await adapter.AssignInstruction(instruction, new MSimulationState(posture, posture), MmuId, session, token).ConfigureAwait(false), "AssignInstruction " + id);
            var ended = false;
            for (var step = 0; step < 30 * 20 && !ended; step++)
            {
                var result = await adapter.DoStep(dt, new MSimulationState(posture, posture), MmuId, session, token).ConfigureAwait(false);
                frame++;
                posture = result.Posture;
                skeleton.SetChannelData(posture);
                var euler = MQuaternionExtensions.ToEuler(skeleton.GetLocalJointRotation(avatarId, MJointType.C4C5Joint));
                var events = result.Events ?? [];
                foreach (var simulationEvent in events)
                {
                    seen.Add($"{simulationEvent.Reference}:{simulationEvent.Type}");
                    await eventsWriter.WriteLineAsync(JsonSerializer.Serialize(new { frame, time = frame * dt, instruction = simulationEvent.Reference, mmu = MmuId, @event = simulationEvent.Type })).ConfigureAwait(false);
                }

                ended = events.Any(e => e.Type == mmiConstants.MSimulationEvent_End);
                csv.WriteField(frame);
                csv.WriteField(frame * dt);
                csv.WriteField(id);
                csv.WriteField(Signed(euler.X));
                csv.WriteField(Signed(euler.Y));
                csv.WriteField(Signed(euler.Z));
                csv.WriteField(string.Join(' ', events.Select(e => e.Type)));
                await csv.NextRecordAsync().ConfigureAwait(false);
            }

            if (!ended)
            {
                throw new InvalidOperationException($"The {id} did not end within 20 s of simulated time.");
            }

            console.WriteLine($"{instruction.Name}: ended after frame {frame} ({(frame * dt).ToString("0.00", CultureInfo.InvariantCulture)} s).");
        }

        await adapter.CloseSession(session, token).ConfigureAwait(false);
        return new Outcome(csvPath, eventsPath, frame, seen, adapterAddress);
    }

    private static async Task<MIPAddress> FindAdapterAsync(MMIRegisterServiceClient register, TimeSpan wait, CancellationToken token)
    {
        var deadline = DateTime.UtcNow + wait;
        while (true)
        {
            var available = await register.GetAvailableMMUs(string.Empty, token).ConfigureAwait(false);
            var match = available.FirstOrDefault(pair => pair.Key.ID == MmuId && pair.Value?.Count > 0);
            if (match.Key != null)
            {
                return match.Value[0];
            }

            if (DateTime.UtcNow > deadline)
            {
                throw new TimeoutException($"No adapter registered with the register offers {MmuId} after {wait.TotalSeconds:0} s; see the Logs folder of the environment.");
            }

            await Task.Delay(200, token).ConfigureAwait(false);
        }
    }

    private static double Signed(double degrees) => Math.Round(degrees > 180 ? degrees - 360 : degrees, 4);

    private static void Require(MBoolResponse response, string what)
    {
        if (!response.Successful)
        {
            throw new InvalidOperationException($"{what} failed: {string.Join(" ", response.LogData ?? [])}");
        }
    }
}
