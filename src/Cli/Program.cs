return await MMICli.CliCommandLine.RunAsync(args).ConfigureAwait(false);
